#include "core/common/trial_record.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pose_json.h"

namespace gengrasp {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "gengrasp-trial";
constexpr int kVersion = 1;
constexpr std::size_t kMaxLinks = 1000;     // a hand has tens
constexpr std::size_t kMaxForces = 10000;   // contact points of one moment
constexpr std::size_t kMaxFrames = 100000;  // 83 minutes at 20 frames per second

// Micrometres are plenty for a picture and keep the file short.
double micro(double v) { return std::round(v * 1e6) / 1e6; }


double number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": is not finite");
  return v;
}

template <int N>
Eigen::Matrix<double, N, 1> vector_of(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != N)
    throw InputError(where + ": must be an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = number(j[static_cast<std::size_t>(i)], where);
  return v;
}

void parse_object(const json& o, const std::string& where, TrialRecord& r) {
  r.object_name = o.value("name", std::string());
  const json& vs = json_member(o, "vertices", where);
  const json& fs_ = json_member(o, "faces", where);
  if (!vs.is_array() || !fs_.is_array()) throw InputError(where + ": vertices and faces must be arrays");
  for (std::size_t i = 0; i < vs.size(); ++i)
    r.object_vertices.push_back(vector_of<3>(vs[i], where + ".vertices[" + std::to_string(i) + "]"));
  const auto n = static_cast<int>(r.object_vertices.size());
  for (std::size_t i = 0; i < fs_.size(); ++i) {
    const std::string at = where + ".faces[" + std::to_string(i) + "]";
    const Eigen::Vector3d f = vector_of<3>(fs_[i], at);
    Eigen::Vector3i face;
    for (int k = 0; k < 3; ++k) {
      if (f[k] != std::floor(f[k]) || f[k] < 0 || f[k] >= n)
        throw InputError(at + ": vertex index " + std::to_string(f[k]) + " is not one of the " +
                         std::to_string(n) + " vertices");
      face[k] = static_cast<int>(f[k]);
    }
    r.object_faces.push_back(face);
  }
}

TrialSnapshot parse_snapshot(const json& s, const std::string& at) {
  TrialSnapshot snap;
  const json& moment = json_member(s, "moment", at);
  if (!moment.is_string()) throw InputError(at + ".moment: must be a string");
  snap.moment = moment.get<std::string>();
  snap.time = number(json_member(s, "t", at), at + ".t");
  snap.X_WH = pose_from_json(json_member(s, "wrist", at), at + ".wrist");
  snap.X_WO = pose_from_json(json_member(s, "object", at), at + ".object");
  if (s.contains("contacts")) snap.hand_object_contacts = static_cast<int>(number(s["contacts"], at + ".contacts"));
  const json& links = json_member(s, "links", at);
  if (!links.is_object()) throw InputError(at + ".links: must map link names to poses");
  if (links.size() > kMaxLinks) throw InputError(at + ".links: more than " + std::to_string(kMaxLinks) + " links");
  for (auto it = links.begin(); it != links.end(); ++it)
    snap.links.emplace_back(it.key(), pose_from_json(it.value(), at + ".links." + it.key()));
  if (s.contains("forces")) {
    const json& f = s["forces"];
    if (!f.is_array() || f.size() > kMaxForces)
      throw InputError(at + ".forces: must be an array of at most " + std::to_string(kMaxForces) + " contacts");
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Eigen::Matrix<double, 6, 1> v = vector_of<6>(f[i], at + ".forces[" + std::to_string(i) + "]");
      snap.forces.push_back({v.head<3>(), v.tail<3>()});
    }
  }
  return snap;
}

// A pose to micrometres and 1e-6 of a quaternion (a frame of playback needs no more).
json short_pose_json(const Pose& X) {
  json j = pose_to_json(X);
  for (const char* key : {"p", "q"})
    for (json& v : j[key]) v = micro(v.get<double>());
  return j;
}

json snapshot_to_json(const TrialSnapshot& s, bool short_poses) {
  auto pose = [&](const Pose& X) { return short_poses ? short_pose_json(X) : pose_to_json(X); };
  json links = json::object();
  for (const auto& [name, X_WL] : s.links) links[name] = pose(X_WL);
  json j = {{"moment", s.moment},
            {"t", micro(s.time)},
            {"wrist", pose(s.X_WH)},
            {"object", pose(s.X_WO)},
            {"contacts", s.hand_object_contacts},
            {"links", links}};
  if (!s.forces.empty()) {
    json forces = json::array();
    for (const ContactForce& c : s.forces)
      forces.push_back({micro(c.p_W.x()), micro(c.p_W.y()), micro(c.p_W.z()), micro(c.f_W.x()), micro(c.f_W.y()),
                        micro(c.f_W.z())});
    j["forces"] = forces;
  }
  return j;
}

}  // namespace

json trial_record_to_json(const TrialRecord& r) {
  json vertices = json::array(), faces = json::array();
  for (const auto& v : r.object_vertices) vertices.push_back({micro(v.x()), micro(v.y()), micro(v.z())});
  for (const auto& f : r.object_faces) faces.push_back({f.x(), f.y(), f.z()});
  json snapshots = json::array();
  for (const TrialSnapshot& s : r.snapshots) snapshots.push_back(snapshot_to_json(s, false));
  json out = {{"format", kFormat},
          {"version", kVersion},
          {"hand", {{"name", r.hand_name}, {"urdf", r.hand_urdf}}},
          {"object", {{"name", r.object_name}, {"vertices", vertices}, {"faces", faces}}},
          {"table",
           {{"size", {r.table_size.x(), r.table_size.y()}},
            {"center", {r.table_center.x(), r.table_center.y()}},
            {"thickness", r.table_thickness}}},
          {"snapshots", snapshots}};
  if (!r.frames.empty()) {
    json frames = json::array();
    for (const TrialSnapshot& s : r.frames) frames.push_back(snapshot_to_json(s, true));
    out["frames"] = frames;
  }
  return out;
}

static TrialRecord parse_trial_record_walk(const std::string& text, const std::string& where, const std::string& base_dir) {
  json j;
  j = parse_json_input(text, where);
  if (!j.is_object() || j.value("format", std::string()) != kFormat)
    throw InputError(where, std::string("is not a trial record (\"format\" is not \"") + kFormat + "\")");
  if (j.value("version", 0) != kVersion)
    throw InputError(where, "version " + j.value("version", json()).dump() + " is not supported (expected " +
                                std::to_string(kVersion) + ")");
  TrialRecord r;
  r.path = where;
  const json& hand = json_member(j, "hand", where);
  r.hand_name = hand.value("name", std::string());
  const json& urdf = json_member(hand, "urdf", where + ": hand");
  if (!urdf.is_string() || urdf.get<std::string>().empty())
    throw InputError(where + ": hand.urdf must be a path");
  const fs::path p(urdf.get<std::string>());
  r.hand_urdf = p.is_absolute() || base_dir.empty() ? p.string() : (fs::path(base_dir) / p).lexically_normal().string();
  parse_object(json_member(j, "object", where), where + ": object", r);
  if (j.contains("table")) {
    const json& t = j["table"];
    if (t.contains("size")) r.table_size = vector_of<2>(t["size"], where + ": table.size");
    if (t.contains("center")) r.table_center = vector_of<2>(t["center"], where + ": table.center");
    if (t.contains("thickness")) r.table_thickness = number(t["thickness"], where + ": table.thickness");
  }
  if (j.contains("outcome") && j["outcome"].is_object()) {
    const json& o = j["outcome"];
    r.lift_success = o.value("lift_success", false);
    r.robust_success = o.value("robust_success", false);
    r.object_rise_m = o.value("object_rise_m", 0.0);
  }
  const json& snaps = json_member(j, "snapshots", where);
  if (!snaps.is_array() || snaps.empty()) throw InputError(where + ": snapshots must be a non-empty array");
  for (std::size_t i = 0; i < snaps.size(); ++i)
    r.snapshots.push_back(parse_snapshot(snaps[i], where + ": snapshots[" + std::to_string(i) + "]"));
  if (j.contains("frames")) {
    const json& frames = j["frames"];
    if (!frames.is_array() || frames.size() > kMaxFrames)
      throw InputError(where + ": frames must be an array of at most " + std::to_string(kMaxFrames) + " frames");
    for (std::size_t i = 0; i < frames.size(); ++i) {
      r.frames.push_back(parse_snapshot(frames[i], where + ": frames[" + std::to_string(i) + "]"));
      if (i > 0 && r.frames[i].time < r.frames[i - 1].time)
        throw InputError(where + ": frames[" + std::to_string(i) + "].t: frames must be in time order");
    }
  }
  return r;
}

TrialRecord parse_trial_record(const std::string& text, const std::string& where, const std::string& base_dir) {
  return interpret_json(where, [&] { return parse_trial_record_walk(text, where, base_dir); });
}

TrialRecord load_trial_record(const std::string& path) {
  const std::string base = fs::path(path).parent_path().string();
  return parse_trial_record(read_file(path), path, base.empty() ? "." : base);
}

const TrialSnapshot* find_snapshot(const TrialRecord& record, const std::string& moment) {
  for (const TrialSnapshot& s : record.snapshots)
    if (s.moment == moment) return &s;
  return nullptr;
}

}  // namespace gengrasp
