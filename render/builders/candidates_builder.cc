#include "render/builders/candidates_builder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/json_input.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/kinematics.h"
#include "core/inference/grasp_io.h"
#include "render/builders/demo_builder.h"
#include "render/builders/hand_builder.h"
#include "render/scene/point_set.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;


std::string path_field(const json& j, const std::string& object, const std::string& key, const std::string& where) {
  const json& v = json_member(json_member(j, object, where), key, where);
  if (!v.is_string() || v.get<std::string>().empty())
    throw InputError(where, "\"" + object + "." + key + "\" is not a file path");
  fs::path p(v.get<std::string>());
  if (p.is_relative()) p = fs::path(where).parent_path() / p;
  return p.lexically_normal().string();
}

}  // namespace

std::vector<Candidate> parse_candidates(const json& j, const HandModel& hand, const std::string& where) {
  return read_grasps(j, hand, where);
}

static CandidateInputs load_candidate_inputs_walk(const std::string& grasps_json) {
  CandidateInputs in;
  in.path = grasps_json;
  const json j = read_grasps_file(grasps_json);
  in.hand = load_hand(path_field(j, "hand", "urdf", grasps_json));
  CloudLoadOptions co;
  const json& cloud = json_member(j, "cloud", grasps_json);
  if (cloud.contains("camera")) co.X_WC = pose_from_json(cloud["camera"], grasps_json + ": cloud.camera");
  in.cloud = load_cloud(path_field(j, "cloud", "path", grasps_json), co);
  in.candidates = parse_candidates(j, in.hand, grasps_json);
  in.table_plane = table_plane_of(j, grasps_json);
  if (in.table_plane) in.table_source = j["table"].value("source", std::string("view"));
  return in;
}

CandidateInputs load_candidate_inputs(const std::string& grasps_json) {
  return interpret_json(grasps_json, [&] { return load_candidate_inputs_walk(grasps_json); });
}

namespace {

constexpr Color kTableColor{0.80f, 0.72f, 0.60f};
constexpr Color kObjectColor{0.30f, 0.52f, 0.78f};

// The view split by the table plane: points on it (within `band`) tan, points above it (the
// object and whatever else stands on the table) blue, shaded by height; and the plane itself,
// translucent, over the extent of its points. Returns the number of points above.
int add_table_and_object(Picture& pic, const PointCloud& cloud, const Eigen::Vector4d& plane, float point_size) {
  constexpr double band = 0.01;  // m: view preparation's table points lie within this
  const Eigen::Vector3d n = plane.head<3>();
  PointSet points;
  points.size = point_size;
  double top = 0.0;
  for (const auto& p : cloud.points)
    if (p.allFinite()) top = std::max(top, n.dot(p.cast<double>()) + plane[3]);
  // A basis of the plane, for the table's extent.
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  double lo_a = INFINITY, hi_a = -INFINITY, lo_b = INFINITY, hi_b = -INFINITY;
  int above = 0;
  for (const auto& pf : cloud.points) {
    if (!pf.allFinite()) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    const double h = n.dot(p) + plane[3];
    Color c = kCloudGrey;
    if (std::abs(h) <= band) {
      c = kTableColor;
      lo_a = std::min(lo_a, a.dot(p)), hi_a = std::max(hi_a, a.dot(p));
      lo_b = std::min(lo_b, b.dot(p)), hi_b = std::max(hi_b, b.dot(p));
    } else if (h > band) {
      const float s = static_cast<float>(0.55 + 0.45 * (h / std::max(top, 1e-6)));  // darker low, lighter high
      c = Color{kObjectColor.r * s, kObjectColor.g * s, std::min(1.0f, kObjectColor.b * s)};
      ++above;
    }
    points.positions.push_back(pf);
    points.colors.push_back(c);
  }
  pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud")).add(std::move(points));
  if (lo_a < hi_a && lo_b < hi_b) {
    DisplayMesh quad;
    const Eigen::Vector3d o = -plane[3] * n;  // the plane's point nearest the origin
    for (const auto& [u, v] : {std::pair{lo_a, lo_b}, {hi_a, lo_b}, {hi_a, hi_b}, {lo_a, hi_b}})
      quad.vertices.push_back((o + (u - a.dot(o)) * a + (v - b.dot(o)) * b - 0.001 * n).cast<float>());
    quad.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};  // both faces
    quad.color = kTableColor;
    quad.opacity = 0.35f;
    pic.scene.root.add_child(Node("table", Pose::Identity(), "table")).add(std::move(quad));
  }
  return above;
}

}  // namespace

Picture make_candidates_picture(const CandidateInputs& in, const CandidateStyle& style) {
  Picture pic;
  pic.fit = view_fit(in.cloud);
  int above = -1;
  if (in.table_plane && style.draw_table) {
    pic.fit.up = in.table_plane->head<3>();  // upright whatever the cloud's frame
    above = add_table_and_object(pic, in.cloud, *in.table_plane, style.point_size);
  } else {
    pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud"))
        .add(grey_cloud(in.cloud.points, pic.fit.up, style.point_size));
  }
  const std::string file = fs::path(in.path).filename().string();
  const int shown = std::min<int>(static_cast<int>(in.candidates.size()), 1 + std::max(0, style.count));
  pic.legend.push_back({std::to_string(in.candidates.size()) + " candidates in " + file +
                        (shown < static_cast<int>(in.candidates.size()) ? ", best " + std::to_string(shown) + " shown" : "")});
  HandWorkspace ws = make_workspace(in.hand);
  for (int i = 0; i < shown; ++i) {
    const Candidate& c = in.candidates[static_cast<std::size_t>(i)];
    forward_kinematics(in.hand, c.X_WH, c.q, ws);
    HandStyle hs;
    hs.color = link_color(i);
    hs.opacity = i == 0 ? 1.0f : style.others_opacity;
    Node node("candidate_" + std::to_string(c.rank), Pose::Identity(), "candidates");
    node.add_child(make_hand_node(in.hand, ws, c.X_WH, hs));
    const Eigen::AlignedBox3d box = hand_bounds(in.hand, ws);
    pic.focus.extend(box);
    TextLabel label;
    label.position = Eigen::Vector3d(box.center().x(), box.center().y(), box.max().z());
    label.text = "#" + std::to_string(c.rank);
    label.color = hs.color;
    label.anchor = TextAnchor::kCenter;
    label.offset_x = 34 * i - 17 * (shown - 1);  // side by side where hands overlap
    label.offset_y = 8;
    node.add(label);
    pic.scene.root.add_child(std::move(node));
    pic.legend.push_back(key_line("#" + std::to_string(c.rank) + "  log L = " + fixed(c.log_likelihood, 2) +
                                      (i == 0 ? "  (best, opaque)" : ""),
                                  hs.color));
  }
  if (shown == 0) pic.legend.push_back({"no candidate in the file", colors::kRed});
  if (above >= 0) {
    pic.legend.push_back(key_line(std::string("table (") + (in.table_source == "given" ? "given" : "fitted to the view") +
                                      ")", kTableColor));
    pic.legend.push_back(key_line("above the table: " + std::to_string(above) + " points", kObjectColor));
  }
  if (!pic.focus.isEmpty()) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.015);
    pic.focus = Eigen::AlignedBox3d(pic.focus.min() - pad, pic.focus.max() + pad);
  }
  pic.fit.margin = 1.0;
  return pic;
}

}  // namespace gengrasp::render
