#include "core/learning/demonstration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pose_json.h"

namespace gengrasp {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFileName = "demonstration.json";

struct Context {
  std::string file;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file, where + ": " + what);
  }
};

const json& require(const Context& c, const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) c.fail(where, std::string("missing \"") + key + "\"");
  return j.at(key);
}

std::string require_string(const Context& c, const json& j, const char* key,
                           const std::string& where) {
  const json& v = require(c, j, key, where);
  if (!v.is_string()) c.fail(where + "." + key, "must be a string");
  return v.get<std::string>();
}

std::string resolve(const std::string& folder, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(folder) / p).lexically_normal().string();
}

std::string relative_to(const std::string& folder, const std::string& path) {
  const fs::path rel = fs::path(path).lexically_relative(folder);
  return rel.empty() ? path : rel.string();
}

Waypoint parse_waypoint(const Context& c, const json& j, const std::string& where) {
  Waypoint w;
  w.X_WH = pose_from_json(require(c, j, "wrist", where), c.file + ": " + where + ".wrist");
  const json& joints = require(c, j, "joints", where);
  if (!joints.is_object()) c.fail(where + ".joints", "must be an object {NAME: value}");
  for (auto it = joints.begin(); it != joints.end(); ++it) {
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      c.fail(where + ".joints." + it.key(), "must be a finite number");
    w.joints[it.key()] = it.value().get<double>();
  }
  return w;
}

}  // namespace

namespace {

Demonstration load_demonstration_file(const std::string& path) {
  const Context c{path};
  const json j = read_json_file(path);
  if (!j.is_object() || j.value("format", "") != "gengrasp-demonstration")
    c.fail("format", "not a gengrasp demonstration (expected \"format\": \"gengrasp-demonstration\")");
  const json& version = require(c, j, "version", "top level");
  if (!version.is_number_integer() || version.get<int>() != Demonstration::kVersion)
    c.fail("version", "unsupported version " + version.dump() + " (this program reads " +
                          std::to_string(Demonstration::kVersion) + ")");
  Demonstration d;
  d.folder = fs::absolute(fs::path(path).parent_path()).lexically_normal().string();
  d.name = j.value("name", fs::path(d.folder).filename().string());
  const json& hand = require(c, j, "hand", "top level");
  d.hand_urdf = resolve(d.folder, require_string(c, hand, "urdf", "hand"));
  d.hand_hash = hand.value("hash", "");
  d.wrist_link = hand.value("wrist_link", "");
  if (!fs::exists(d.hand_urdf)) c.fail("hand.urdf", "hand file " + d.hand_urdf + " not found");
  if (!d.hand_hash.empty() && file_hash(d.hand_urdf) != d.hand_hash)
    c.fail("hand.hash", "the hand file " + d.hand_urdf +
                            " changed since this demonstration was recorded (hash mismatch)");
  if (j.contains("object")) {
    d.object_name = j["object"].value("name", "");
    if (j["object"].contains("pose")) d.X_WO = pose_from_json(j["object"]["pose"], c.file + ": object.pose");
  }
  const json& traj = require(c, j, "trajectory", "top level");
  if (!traj.is_array() || traj.empty()) c.fail("trajectory", "must be a non-empty array of waypoints");
  for (size_t i = 0; i < traj.size(); ++i)
    d.trajectory.push_back(parse_waypoint(c, traj[i], "trajectory[" + std::to_string(i) + "]"));
  d.approach_index = j.value("approach_index", 0);
  if (d.approach_index < 0 || d.approach_index >= static_cast<int>(d.trajectory.size()))
    c.fail("approach_index", "out of range 0.." + std::to_string(d.trajectory.size() - 1));
  const json& views = require(c, j, "views", "top level");
  if (!views.is_array() || views.empty()) c.fail("views", "must be a non-empty array");
  for (size_t i = 0; i < views.size(); ++i) {
    const std::string where = "views[" + std::to_string(i) + "]";
    DemonstrationView v;
    v.cloud_path = resolve(d.folder, require_string(c, views[i], "cloud", where));
    if (!fs::exists(v.cloud_path)) c.fail(where + ".cloud", "cloud file " + v.cloud_path + " not found");
    if (views[i].contains("camera")) v.X_WC = pose_from_json(views[i]["camera"], c.file + ": " + where + ".camera");
    d.views.push_back(v);
  }
  return d;
}

}  // namespace

void save_demonstration(const Demonstration& d) {
  json j;
  j["format"] = "gengrasp-demonstration";
  j["version"] = Demonstration::kVersion;
  j["name"] = d.name;
  j["hand"] = {{"urdf", relative_to(d.folder, d.hand_urdf)}, {"hash", d.hand_hash}};
  if (!d.wrist_link.empty()) j["hand"]["wrist_link"] = d.wrist_link;
  j["object"] = {{"name", d.object_name}};
  if (d.X_WO) j["object"]["pose"] = pose_to_json(*d.X_WO);
  j["trajectory"] = json::array();
  for (const Waypoint& w : d.trajectory) j["trajectory"].push_back({{"wrist", pose_to_json(w.X_WH)}, {"joints", w.joints}});
  j["approach_index"] = d.approach_index;
  j["views"] = json::array();
  for (const DemonstrationView& v : d.views) {
    json jv = {{"cloud", relative_to(d.folder, v.cloud_path)}};
    if (v.X_WC) jv["camera"] = pose_to_json(*v.X_WC);
    j["views"].push_back(jv);
  }
  fs::create_directories(d.folder);
  write_file_atomic((fs::path(d.folder) / kFileName).string(), j.dump(2) + "\n");
}


Demonstration load_demonstration(const std::string& path_in) {
  std::string path = path_in;
  if (fs::is_directory(path)) path = (fs::path(path) / kFileName).string();
  return interpret_json(path, [&] { return load_demonstration_file(path); });
}

std::vector<Demonstration> load_demonstrations(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, "not a folder of demonstrations");
  std::vector<std::string> folders;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / kFileName)) folders.push_back(e.path().string());
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) throw InputError(dir, "holds no demonstration (no */demonstration.json)");
  std::vector<Demonstration> out;
  for (const auto& f : folders) out.push_back(load_demonstration(f));
  return out;
}

}  // namespace gengrasp
