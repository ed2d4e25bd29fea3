#include "render/builders/trial_builder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/common/error.h"
#include "render/scene/draw_list.h"
#include "render/scene/point_set.h"
#include "render/scene/primitives.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {
namespace {

namespace fs = std::filesystem;

// Faces meeting at more than this angle keep their own normals (an edge of a box),
// below it they share one (the side of a bottle).
constexpr double kCreaseDeg = 40.0;

// The object's mesh with a vertex per face corner and normals averaged only
// across faces within kCreaseDeg of each other, so boxes keep their edges.
DisplayMesh object_mesh(const TrialRecord& r, const Color& color) {
  const std::size_t nv = r.object_vertices.size();
  std::vector<Eigen::Vector3d> face_normal;  // area-weighted (not unit)
  std::vector<std::vector<std::uint32_t>> faces_of(nv);
  for (std::size_t f = 0; f < r.object_faces.size(); ++f) {
    const Eigen::Vector3i& t = r.object_faces[f];
    const Eigen::Vector3d& a = r.object_vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = r.object_vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = r.object_vertices[static_cast<std::size_t>(t[2])];
    face_normal.push_back((b - a).cross(c - a));
    for (int k = 0; k < 3; ++k) faces_of[static_cast<std::size_t>(t[k])].push_back(static_cast<std::uint32_t>(f));
  }
  const double cos_crease = std::cos(kCreaseDeg * M_PI / 180.0);
  DisplayMesh m;
  m.color = color;
  for (std::size_t f = 0; f < r.object_faces.size(); ++f) {
    const Eigen::Vector3d nf = face_normal[f].normalized();
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(r.object_faces[f][k]);
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (std::uint32_t g : faces_of[v])
        if (face_normal[g].normalized().dot(nf) >= cos_crease) n += face_normal[g];
      m.vertices.push_back(r.object_vertices[v].cast<float>());
      m.normals.push_back((n.norm() > 0 ? n.normalized() : nf).cast<float>());
    }
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

std::vector<const TrialSnapshot*> chosen_moments(const TrialRecord& r, const TrialStyle& style) {
  std::vector<const TrialSnapshot*> out;
  if (style.moments.empty()) {
    for (const TrialSnapshot& s : r.snapshots) out.push_back(&s);
    return out;
  }
  for (const std::string& m : style.moments) {
    const TrialSnapshot* s = find_snapshot(r, m);
    if (!s) {
      std::string have;
      for (const TrialSnapshot& t : r.snapshots) have += (have.empty() ? "" : ", ") + t.moment;
      throw InputError("--moment", "'" + m + "' was not recorded in " + r.path + " (recorded: " + have + ")");
    }
    out.push_back(s);
  }
  return out;
}

// The hand's links at their recorded poses (world), under a node "hand".
Node hand_at(const TrialInputs& in, const TrialSnapshot& s, const Color& color) {
  Node hand("hand", Pose::Identity(), "hand");
  for (const auto& [name, X_WL] : s.links) {
    const int l = in.hand.link_index(name);
    if (l < 0)
      throw InputError(in.record.path, "link '" + name + "' of the " + s.moment + " snapshot is not a link of hand '" +
                                           in.hand.name() + "' (give the trial's hand with --hand)");
    hand.add_child(make_link_node(in.hand, l, X_WL, color, 1.0f, name));
  }
  return hand;
}

TextLabel panel_label(const Eigen::Vector3d& at, const std::string& text, int offset_y, const Color& color) {
  TextLabel label;
  label.position = at;
  label.text = text;
  label.color = color;
  label.anchor = TextAnchor::kCenter;
  label.offset_x = 0;
  label.offset_y = offset_y;
  return label;
}

std::string outcome_text(const TrialRecord& r) {
  return std::string("lift ") + (r.lift_success ? "SUCCESS" : "failure") + " (object rose " +
         fixed(r.object_rise_m, 3) + " m), robust " + (r.robust_success ? "SUCCESS" : "failure");
}

}  // namespace

TrialInputs load_trial_inputs(const std::string& trial_json, const std::string& hand_urdf) {
  TrialRecord record = load_trial_record(trial_json);
  const std::string urdf = hand_urdf.empty() ? record.hand_urdf : hand_urdf;
  if (!fs::exists(urdf))
    throw InputError(trial_json, "names hand " + urdf + ", which is not there (give --hand URDF)");
  HandModel hand = load_hand(urdf);
  if (!record.hand_name.empty() && record.hand_name != hand.name())
    std::cerr << "gengrasp: warning: " << trial_json << " was recorded with hand '" << record.hand_name
              << "', drawing it with '" << hand.name() << "'\n";
  return {std::move(record), std::move(hand)};
}

Picture make_trial_picture(const TrialInputs& in, const TrialStyle& style) {
  const TrialRecord& r = in.record;
  const std::vector<const TrialSnapshot*> moments = chosen_moments(r, style);
  // Panels are drawn relative to where the object stood at the first moment, on
  // the table top, turned by style.yaw_deg about z: seen from -y of the panel
  // (panels side by side along x), the world is seen from a little to the side.
  const Eigen::Vector3d start = r.snapshots.front().X_WO.translation();
  const Pose X_PW =
      make_pose(Eigen::Vector3d::Zero(),
                Eigen::Quaterniond(Eigen::AngleAxisd(style.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()))) *
      make_pose(Eigen::Vector3d(-start.x(), -start.y(), 0.0), Eigen::Quaterniond::Identity());
  const DisplayMesh object = object_mesh(r, style.object_color);
  std::vector<Node> contents;
  Eigen::AlignedBox3d box;  // of every panel's content, in panel coordinates
  for (const TrialSnapshot* s : moments) {
    Node content("content", X_PW);
    content.add_child(Node("object", s->X_WO, "object")).add(object);
    content.add_child(hand_at(in, *s, style.hand_color));
    Scene probe;
    probe.root.add_child(content);
    box.extend(scene_bounds(probe));
    contents.push_back(std::move(content));
  }
  if (box.isEmpty()) box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  // A round patch of table under each panel, wide enough for what stands on it.
  const double radius = std::max(0.08, 0.55 * std::max(box.sizes().x(), box.sizes().y()));
  const double thickness = std::min(std::max(r.table_thickness, 0.005), 0.02);
  box.extend(Eigen::Vector3d(-radius, -radius, -thickness));
  box.extend(Eigen::Vector3d(radius, radius, 0.0));

  Picture pic;
  pic.fit.view_direction = Eigen::Vector3d(0.0, -1.0, 0.5);
  pic.fit.up = Eigen::Vector3d::UnitZ();
  pic.fit.vertical_fov_deg = 25.0;
  pic.fit.margin = 1.0;
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX();  // of the view above
  const double pitch = style.spacing * std::max(box.sizes().x(), 2.0 * radius);
  const int n = static_cast<int>(moments.size());
  const Eigen::Vector3d top(0.0, 0.0, box.max().z());
  for (int i = 0; i < n; ++i) {
    const TrialSnapshot& s = *moments[static_cast<std::size_t>(i)];
    const Eigen::Vector3d offset = right * pitch * (i - 0.5 * (n - 1));
    Node panel("moment_" + s.moment, make_pose(offset, Eigen::Quaterniond::Identity()));
    DisplayMesh table = make_cylinder(radius, thickness, style.table_color, Tessellation{48, 2});
    panel.add_child(Node("table", make_pose(Eigen::Vector3d(0, 0, -0.5 * thickness), Eigen::Quaterniond::Identity()),
                         "table"))
        .add(std::move(table));
    panel.add_child(std::move(contents[static_cast<std::size_t>(i)]));
    Node& label = panel.add_child(Node("label", Pose::Identity(), "labels"));
    const Color grey{0.3f, 0.3f, 0.3f};
    label.add(panel_label(top, s.moment, 44, colors::kBlack));
    label.add(panel_label(top, "t = " + fixed(s.time, 2) + " s", 26, grey));
    label.add(panel_label(top, std::to_string(s.hand_object_contacts) + " contacts", 8, grey));
    pic.focus.extend(Eigen::Vector3d(offset + box.min()));
    pic.focus.extend(Eigen::Vector3d(offset + box.max()));
    pic.scene.root.add_child(std::move(panel));
  }
  const std::string object_name = r.object_name.empty() ? "the object" : r.object_name;
  const std::string hand_name = in.hand.name().empty() ? "the hand" : in.hand.name();
  pic.legend.push_back(
      {"Trial of " + hand_name + " on " + object_name + " (" + fs::path(r.path).filename().string() + ")"});
  pic.legend.push_back({outcome_text(r), r.lift_success ? colors::kGreen : colors::kRed});
  // Room above the panels for their three label lines.
  pic.focus.extend(Eigen::Vector3d(pic.focus.center().x(), pic.focus.center().y(), box.max().z() + 0.12 * box.sizes().z()));
  return pic;
}

Picture make_trial_frame_picture(const TrialInputs& in, std::size_t frame, const TrialFrameStyle& style) {
  const TrialRecord& r = in.record;
  if (frame >= r.frames.size())
    throw InputError(r.path, "has " + std::to_string(r.frames.size()) + " frames, not a frame " + std::to_string(frame));
  const TrialSnapshot& f = r.frames[frame];
  // Framed on the whole trial: every frame's object and links (their origins), and the table patch.
  const Eigen::Vector3d start = r.frames.front().X_WO.translation();
  Eigen::AlignedBox3d box;
  for (const TrialSnapshot& s : r.frames) {
    box.extend(s.X_WO.translation());
    for (const auto& link : s.links) box.extend(link.second.translation());
  }
  const double radius = std::max(0.1, 0.6 * std::max(box.sizes().x(), box.sizes().y()));
  const double thickness = std::min(std::max(r.table_thickness, 0.005), 0.02);
  Picture pic;
  pic.fit.view_direction =
      Eigen::AngleAxisd(-style.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.0, -1.0, 0.5);
  pic.fit.up = Eigen::Vector3d::UnitZ();
  pic.fit.vertical_fov_deg = 30.0;
  pic.fit.margin = 1.1;
  pic.scene.root
      .add_child(Node("table", make_pose(Eigen::Vector3d(start.x(), start.y(), -0.5 * thickness), Eigen::Quaterniond::Identity()),
                      "table"))
      .add(make_cylinder(radius, thickness, style.table_color, Tessellation{48, 2}));
  pic.scene.root.add_child(Node("object", f.X_WO, "object")).add(object_mesh(r, style.object_color));
  pic.scene.root.add_child(hand_at(in, f, style.hand_color));
  Node& forces = pic.scene.root.add_child(Node("forces", Pose::Identity(), "forces"));
  PointSet points;
  points.color = style.force_color;
  points.size = 6.0f;
  double total = 0.0;
  for (const ContactForce& c : f.forces) {
    total += c.f_W.norm();
    points.positions.push_back(c.p_W.cast<float>());
    if (c.f_W.norm() < style.min_force) continue;
    // Ending at the contact, pointing the way the hand pushes: outside the object, in view.
    Arrow a;
    a.tail = c.p_W - style.metres_per_newton * c.f_W;
    a.head = c.p_W;
    a.color = style.force_color;
    a.shaft_radius = 0.0012;
    forces.add(a);
  }
  if (!points.positions.empty()) forces.add(points);
  pic.focus = box;
  pic.focus.extend(Eigen::Vector3d(start.x() - radius, start.y() - radius, 0.0));
  pic.focus.extend(Eigen::Vector3d(start.x() + radius, start.y() + radius, box.max().z()));
  const std::string object_name = r.object_name.empty() ? "the object" : r.object_name;
  const std::string hand_name = in.hand.name().empty() ? "the hand" : in.hand.name();
  pic.legend.push_back(
      {"Trial of " + hand_name + " on " + object_name + " (" + fs::path(r.path).filename().string() + ")"});
  pic.legend.push_back({outcome_text(r), r.lift_success ? colors::kGreen : colors::kRed});
  pic.legend.push_back({"t = " + fixed(f.time, 2) + " s of " + fixed(r.frames.back().time, 2) + ", " + f.moment + ", " +
                        std::to_string(f.forces.size()) + " contacts, " + fixed(total, 1) + " N on the object"});
  return pic;
}

}  // namespace gengrasp::render
