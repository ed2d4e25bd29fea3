#include "hardware/teach/teach.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "core/common/pose_json.h"
#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/learning/learner.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_close.h"
#include "hardware/sim/trial/settle.h"
#include "hardware/teach/close_to_contact.h"

namespace gengrasp::hardware {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::map<std::string, double> joints_of(const json& j, const std::string& file, const std::string& key) {
  std::map<std::string, double> out;
  if (!j.is_object()) throw InputError(file, key + ": expected {\"JOINT\": value, ...}");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!it.value().is_number()) throw InputError(file, key + "." + it.key() + ": must be a number");
    out[it.key()] = it.value().get<double>();
  }
  return out;
}

// Area-uniform samples of a triangle mesh, moved by X_WO.
std::vector<Eigen::Vector3d> sample_mesh(const TriangleMesh& mesh, const Pose& X_WO, int count, Rng& rng) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[static_cast<size_t>(f[0])], b = mesh.vertices[static_cast<size_t>(f[1])],
                          c = mesh.vertices[static_cast<size_t>(f[2])];
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count && total > 0; ++i) {
    const size_t k = static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), rng.uniform() * total) -
                                         cumulative.begin());
    const auto& f = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3d a = mesh.vertices[static_cast<size_t>(f[0])], b = mesh.vertices[static_cast<size_t>(f[1])],
                          c = mesh.vertices[static_cast<size_t>(f[2])];
    out.push_back(X_WO * (a + u * (b - a) + v * (c - a)));
  }
  return out;
}


json read_spec(const std::string& spec_path) {
  json spec = read_json_file(spec_path);
  if (!spec.is_object()) throw InputError(spec_path, "a teaching spec must be a JSON object");
  return spec;
}

// The spec's `key`, a path relative to the spec's folder, made absolute.
std::string spec_path_of(const json& spec, const std::string& spec_path, const char* key) {
  if (!spec.contains(key) || !spec[key].is_string()) throw InputError(spec_path, std::string("missing \"") + key + "\"");
  const fs::path base = fs::absolute(spec_path).parent_path();
  return (base / spec[key].get<std::string>()).lexically_normal().string();
}

// The spec's "close": "physics" (default) or "kinematic".
std::string spec_close(const json& spec, const std::string& spec_path) {
  if (!spec.contains("close")) return "physics";
  const json& v = spec["close"];
  if (!v.is_string() || (v.get<std::string>() != "physics" && v.get<std::string>() != "kinematic"))
    throw InputError(spec_path, "close: expected \"physics\" or \"kinematic\"");
  return v.get<std::string>();
}

// h^g: the hand closed from q_open towards q_closed until its fingers touch, in physics (the wrist
// moved in from p_HS, the approach's start in the hand frame at the grasp) or kinematically against
// points sampled on the object's surface; what was found goes into `result`.
Eigen::VectorXd close_hand(const std::string& method, const sim::Scene& scene, const sim::ObjectModel& object,
                           const sim::SettledObject& settled, const HandModel& hand, const Pose& X_WH,
                           const Eigen::Vector3d& p_HS, const Eigen::VectorXd& q_open,
                           const Eigen::VectorXd& q_closed, const TeachOptions& options, TeachResult& result) {
  result.close_method = method;
  if (method == "physics") {
    sim::PhysicsCloseParams params = options.physics_close;
    params.p_HS = p_HS;  // the hand moves in from the approach's start, as the trial's reach does
    result.physics_close = sim::close_in_physics(scene, object, settled, hand, X_WH, q_open, q_closed, params);
    result.closed_in_physics = true;
    for (const sim::LinkTouch& t : result.physics_close.touching) result.touching_link_names.push_back(t.link);
    result.touching_links = static_cast<int>(result.touching_link_names.size());
    return result.physics_close.q;
  }
  Rng rng(scene.seed ^ 0x7EAC4ULL);
  const std::vector<Eigen::Vector3d> p_WO = sample_mesh(object.visual, settled.X_WO, 20000, rng);
  const CloseResult contact = close_to_contact(hand, X_WH, q_open, q_closed, p_WO);
  for (int l : contact.touching_links) result.touching_link_names.push_back(hand.link(l).name);
  result.touching_links = static_cast<int>(result.touching_link_names.size());
  return contact.q;
}

double spec_squeeze(const json& spec, const std::string& spec_path) {
  const json& v = spec.contains("squeeze") ? spec["squeeze"] : json(0.3);
  if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 3.0))
    throw InputError(spec_path, "squeeze: expected a number from 0 to 3");
  return v.get<double>();
}

}  // namespace

std::vector<sim::CameraSpec> teaching_cameras(const Eigen::Vector3d& centre, int views, double distance) {
  std::vector<sim::CameraSpec> cameras;
  for (int k = 0; k < views; ++k) {
    const double az = 2.0 * M_PI * k / views + 0.3;
    const double el = (k % 2 ? 55.0 : 35.0) * M_PI / 180.0;
    sim::CameraSpec cam;
    cam.look_from = centre + distance * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    cam.look_at = centre;
    cameras.push_back(cam);
  }
  return cameras;
}

sim::TrialOutcome replay_demonstration(const std::string& spec_path, const std::string& demo_dir) {
  const json spec = read_spec(spec_path);
  const sim::Scene scene = sim::load_scene(spec_path_of(spec, spec_path, "scene"));
  const double squeeze = spec_squeeze(spec, spec_path);
  const Demonstration demo = load_demonstration(demo_dir);
  const HandModel hand = load_hand(demo.hand_urdf);
  const sim::ObjectModel object = sim::build_object(scene.object);
  const sim::SettledObject settled = sim::settle_object(scene, object);
  motion::Grasp g;
  g.where = demo.folder;
  const std::string where = demo.folder + "/demonstration.json: trajectory";
  for (size_t i = static_cast<size_t>(demo.approach_index); i < demo.trajectory.size(); ++i)
    g.wrist_path.push_back(demo.trajectory[i].X_WH);
  g.pregrasp = clamp_to_limits(hand, joint_vector(hand, demo.trajectory[static_cast<size_t>(demo.approach_index)].joints, where));
  g.grasp = clamp_to_limits(hand, joint_vector(hand, demo.trajectory.back().joints, where));
  g.squeeze = motion::extrapolate_squeeze(hand, g.pregrasp, g.grasp, squeeze);
  return sim::run_trial(scene, object, settled, hand, g, scene.seed);
}

static TeachSpec read_teach_spec_walk(const std::string& spec_path) {
  const json spec = read_spec(spec_path);
  TeachSpec t;
  t.path = spec_path;
  t.scene = spec_path_of(spec, spec_path, "scene");
  t.hand = spec_path_of(spec, spec_path, "hand");
  t.name = spec.value("name", fs::path(spec_path).stem().string());
  if (!spec.contains("wrist_in_object")) throw InputError(spec_path, "missing \"wrist_in_object\"");
  t.X_OH = pose_from_json(spec.at("wrist_in_object"), spec_path + ": wrist_in_object");
  t.preshape = joints_of(spec.value("preshape", json::object()), spec_path, "preshape");
  t.closed = joints_of(spec.value("closed", json::object()), spec_path, "closed");
  if (spec.contains("approach_axis")) {
    const auto& a = spec["approach_axis"];
    if (!a.is_array() || a.size() != 3) throw InputError(spec_path, "approach_axis: expected [x, y, z]");
    t.approach_axis = Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
    if (t.approach_axis.norm() < 1e-9) throw InputError(spec_path, "approach_axis: zero vector");
    t.approach_axis.normalize();
  }
  t.approach_distance = spec.value("approach_distance", 0.10);
  if (!(t.approach_distance >= 0.0 && t.approach_distance <= 1.0))
    throw InputError(spec_path, "approach_distance: expected 0 to 1 [m]");
  t.views = spec.value("views", 7);
  t.view_distance = spec.value("view_distance", 0.7);
  if (!(t.view_distance > 0.0 && t.view_distance <= 10.0))
    throw InputError(spec_path, "view_distance: expected more than 0 and at most 10 [m]");
  if (t.views < 1 || t.views > 32) throw InputError(spec_path, "views: expected 1 to 32");
  t.squeeze = spec_squeeze(spec, spec_path);
  t.close = spec_close(spec, spec_path);
  t.crop_radius = spec.value("crop_radius", 0.3);
  if (!(t.crop_radius > 0.0)) throw InputError(spec_path, "crop_radius: expected a positive distance [m]");
  return t;
}

TeachSpec read_teach_spec(const std::string& spec_path) {
  return interpret_json(spec_path, [&] { return read_teach_spec_walk(spec_path); });
}

void teach_postures(const TeachSpec& spec, const HandModel& hand, Eigen::VectorXd& q_open, Eigen::VectorXd& q_closed) {
  const std::string& spec_path = spec.path;
  q_open = clamp_to_limits(hand, joint_vector(hand, spec.preshape, spec_path + ": preshape"));
  q_closed = q_open;
  for (const auto& [name, v] : spec.closed) {
    const int d = hand.dof_index(name);
    if (d < 0) throw InputError(spec_path, "closed: '" + name + "' is not an actuated joint of " + hand.name());
    const double lo = hand.lower_limits()[d], hi = hand.upper_limits()[d];
    if (!(v >= lo - 1e-6 && v <= hi + 1e-6))  // a target the hand cannot reach is a mistake in the spec
      throw InputError(spec_path, "closed: '" + name + "' = " + std::to_string(v) + " is outside its joint limits [" +
                                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
    q_closed[d] = v;
  }
}

static TeachResult teach_walk(const std::string& spec_path, const std::string& out_dir, const TeachOptions& options) {
  const TeachSpec t = read_teach_spec_walk(spec_path);
  const sim::Scene scene_in = sim::load_scene(t.scene);
  const std::string& urdf = t.hand;
  const HandModel hand = load_hand(urdf);
  const Pose& X_OH = t.X_OH;
  const Eigen::Vector3d& axis = t.approach_axis;
  const double approach = t.approach_distance;
  const int views = t.views;
  const double distance = t.view_distance;
  const double squeeze = t.squeeze;
  const std::string& close_method = t.close;
  const double crop = t.crop_radius;

  // The object as the camera and the hand find it: settled on the table.
  sim::Scene scene = scene_in;
  const sim::ObjectModel object = sim::build_object(scene.object);
  const sim::SettledObject settled = sim::settle_object(scene, object);
  const Pose X_WH = settled.X_WO * X_OH;

  // h^t: the pre-shape; h^g: closed until each finger touches.
  Eigen::VectorXd q_open, q_closed;
  teach_postures(t, hand, q_open, q_closed);
  TeachResult result;
  const Eigen::VectorXd q_grasp =
      close_hand(close_method, scene, object, settled, hand, X_WH, axis * approach, q_open, q_closed, options, result);
  Demonstration& d = result.demo;
  d.name = t.name;
  if (options.record) {
    d.folder = fs::absolute(out_dir).lexically_normal().string();
    fs::create_directories(d.folder);
  }
  d.hand_urdf = fs::absolute(urdf).lexically_normal().string();
  d.hand_hash = file_hash(urdf);
  d.object_name = object.name;
  d.X_WO = settled.X_WO;
  Waypoint w_t, w_g;
  w_t.X_WH = X_WH * make_pose(axis * approach, Eigen::Quaterniond::Identity());
  w_g.X_WH = X_WH;
  for (int i = 0; i < hand.num_dof(); ++i) {
    w_t.joints[hand.dof_names()[static_cast<size_t>(i)]] = q_open[i];
    w_g.joints[hand.dof_names()[static_cast<size_t>(i)]] = q_grasp[i];
  }
  d.trajectory = {w_t, w_g};
  d.approach_index = 0;

  // Views on a ring around the object, alternating between two heights.
  const Eigen::Vector3d centre = settled.X_WO.translation() + Eigen::Vector3d(0, 0, 0.06);
  scene.cameras = teaching_cameras(centre, views, distance);
  for (int k = 0; k < views && options.record; ++k) {
    Capture cap = capture_view(scene, object, settled, k);
    // Keep the object's neighbourhood (organised, far points NaN) and compress: small files to bundle.
    const Eigen::Vector3f c = centre.cast<float>();
    for (Eigen::Vector3f& p : cap.cloud.points)
      if (is_finite_point(p) && (p - c).norm() > crop) p.setConstant(std::numeric_limits<float>::quiet_NaN());
    const std::string file = (fs::path(d.folder) / ("view" + std::to_string(k) + ".pcd")).string();
    PcdWriteOptions compressed;
    compressed.encoding = PcdEncoding::kBinaryCompressed;
    save_pcd(file, cap.cloud, compressed);
    d.views.push_back({file, cap.cloud.X_WC});
  }
  if (options.record) save_demonstration(d);

  if (options.run_trial) {
    motion::Grasp g;
    g.where = spec_path;
    g.wrist_path = {w_t.X_WH, w_g.X_WH};
    g.pregrasp = q_open;
    g.grasp = q_grasp;
    g.squeeze = motion::extrapolate_squeeze(hand, q_open, q_grasp, squeeze);
    const sim::TrialOutcome out = sim::run_trial(scene, object, settled, hand, g, scene.seed);
    result.trial = out;
    result.trial_run = true;
    result.lift_success = out.lift_success;
    result.object_rise_m = out.object_rise_m;
  }
  return result;
}

TeachResult teach(const std::string& spec_path, const std::string& out_dir, const TeachOptions& options) {
  return interpret_json(spec_path, [&] { return teach_walk(spec_path, out_dir, options); });
}

}  // namespace gengrasp::hardware
