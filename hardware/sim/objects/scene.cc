#include "hardware/sim/objects/scene.h"

#include <cstdlib>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "hardware/sim/objects/procedural_object.h"

namespace gengrasp::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Reads keys of one JSON object, with messages that name the file and key.
class Reader {
 public:
  Reader(const json& j, std::string where, std::string context)
      : j_(j), where_(std::move(where)), context_(std::move(context)) {
    if (!j_.is_object()) fail(context_, "must be a JSON object");
  }

  bool has(const std::string& key) const { return j_.contains(key); }
  const json& raw(const std::string& key) const { return j_.at(key); }
  std::string key_name(const std::string& key) const { return context_.empty() ? key : context_ + "." + key; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(where_, (key.empty() ? std::string("scene") : "'" + key + "'") + " " + what);
  }

  void allow_only(const std::set<std::string>& keys) const {
    for (const auto& [key, value] : j_.items())
      if (!keys.count(key)) fail(key_name(key), "is not a known key");
  }

  double number(const std::string& key) const {
    const json& v = j_.at(key);
    if (!v.is_number()) fail(key_name(key), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key_name(key), "must be finite");
    return d;
  }

  std::string string(const std::string& key) const {
    const json& v = j_.at(key);
    if (!v.is_string()) fail(key_name(key), "must be a string");
    return v.get<std::string>();
  }

  Eigen::VectorXd vector(const std::string& key, int n) const { return vector_of(j_.at(key), key_name(key), n); }

  Eigen::VectorXd vector_of(const json& v, const std::string& name, int n) const {
    if (!v.is_array() || static_cast<int>(v.size()) != n)
      fail(name, "must be an array of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      if (!v[i].is_number()) fail(name, "must be an array of " + std::to_string(n) + " numbers");
      out[i] = v[i].get<double>();
      if (!std::isfinite(out[i])) fail(name, "must hold finite numbers");
    }
    return out;
  }

  const std::string& where() const { return where_; }

 private:
  const json& j_;
  std::string where_;
  std::string context_;
};

// "shared:REL" names a file of the third-party data folder beside the repository (YCB meshes,
// scans), which a clone alone does not have: GENGRASP_SHARED_DIR when set, else the folder the
// build was configured with. Other relative paths start at `base_dir`.
constexpr const char* kSharedPrefix = "shared:";

std::string shared_data_dir() {
  const char* env = std::getenv("GENGRASP_SHARED_DIR");
  if (env && *env) return env;
#ifdef GENGRASP_DEFAULT_SHARED_DIR
  return GENGRASP_DEFAULT_SHARED_DIR;
#else
  return "../shared";
#endif
}

bool is_shared_path(const std::string& path) { return path.rfind(kSharedPrefix, 0) == 0; }

std::string resolve_path(const std::string& path, const std::string& base_dir) {
  if (is_shared_path(path))
    return (fs::path(shared_data_dir()) / path.substr(std::char_traits<char>::length(kSharedPrefix))).lexically_normal().string();
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(base_dir) / p).lexically_normal().string();
}

// What a missing file's message adds when the file is one of the shared folder's.
std::string shared_hint(const std::string& path) {
  return is_shared_path(path) ? " (" + path + ": a file of the shared data folder, " + shared_data_dir() +
                                    "; set GENGRASP_SHARED_DIR to the folder that holds it)"
                              : "";
}

ObjectSpec parse_object_json(const json& j, const std::string& where, const std::string& base_dir);

ObjectSpec parse_object(const json& j, const std::string& where, const std::string& base_dir) {
  if (j.is_string()) {
    // An object file: its own relative paths start at its own folder.
    const std::string file = resolve_path(j.get<std::string>(), base_dir);
    if (!fs::is_regular_file(file)) throw InputError(where, "object file not found: " + file);
    const json k = read_json_file(file);
    return parse_object_json(k, file, fs::path(file).parent_path().string());
  }
  return parse_object_json(j, where, base_dir);
}

ObjectSpec parse_object_json(const json& j, const std::string& where, const std::string& base_dir) {
  const Reader r(j, where, "object");
  r.allow_only({"mesh", "collision", "procedural", "params", "scale", "mass", "density", "friction", "name",
                "decomposition"});
  ObjectSpec s;
  s.where = where;
  if (r.has("mesh") == r.has("procedural")) r.fail("object", "needs exactly one of \"mesh\" and \"procedural\"");
  if (r.has("mesh")) {
    s.mesh = resolve_path(r.string("mesh"), base_dir);
    if (!fs::is_regular_file(s.mesh)) throw InputError(where, "object mesh not found: " + s.mesh + shared_hint(r.string("mesh")));
    s.name = fs::path(s.mesh).stem().string();
    if (r.has("collision")) {
      const json& c = r.raw("collision");
      std::vector<std::string> files;
      if (c.is_string()) {
        files.push_back(c.get<std::string>());
      } else if (c.is_array()) {
        for (const json& f : c) {
          if (!f.is_string()) r.fail("object.collision", "must be a file name or a list of file names");
          files.push_back(f.get<std::string>());
        }
      } else {
        r.fail("object.collision", "must be a file name or a list of file names");
      }
      for (const auto& f : files) {
        s.collision.push_back(resolve_path(f, base_dir));
        if (!fs::is_regular_file(s.collision.back()))
          throw InputError(where, "object collision mesh not found: " + s.collision.back() + shared_hint(f));
      }
    }
  } else {
    if (r.has("collision")) r.fail("object.collision", "applies to meshes, not procedural objects");
    s.procedural = r.string("procedural");
    s.name = s.procedural;
    const auto names = procedural_names();
    if (std::find(names.begin(), names.end(), s.procedural) == names.end()) {
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      r.fail("object.procedural", "names no procedural object: '" + s.procedural + "' (known: " + known + ")");
    }
    if (r.has("params")) {
      const Reader p(r.raw("params"), where, "object.params");
      for (const auto& [key, value] : r.raw("params").items()) s.params[key] = p.number(key);
    }
    make_procedural(s.procedural, s.params, where);  // unknown or inconsistent parameters fail here
  }
  if (r.has("scale")) {
    const json& v = r.raw("scale");
    s.scale = v.is_number() ? Eigen::Vector3d::Constant(r.number("scale"))
                            : Eigen::Vector3d(r.vector("scale", 3));
    if ((s.scale.array() <= 0).any()) r.fail("object.scale", "must be positive");
  }
  if (r.has("mass")) {
    s.mass = r.number("mass");
    if (!(*s.mass > 0)) r.fail("object.mass", "must be positive (kg), got " + std::to_string(*s.mass));
  }
  if (r.has("density")) {
    s.density = r.number("density");
    if (!(*s.density > 0)) r.fail("object.density", "must be positive (kg/m^3), got " + std::to_string(*s.density));
  }
  if (s.mass && s.density) r.fail("object", "gives both \"mass\" and \"density\"; give one");
  if (r.has("friction")) {
    const Eigen::VectorXd f = r.vector("friction", 3);
    if ((f.array() < 0).any() || f[0] <= 0) r.fail("object.friction", "must be positive");
    s.friction = {f[0], f[1], f[2]};
  }
  if (r.has("name")) s.name = r.string("name");
  if (r.has("decomposition")) {
    const Reader d(r.raw("decomposition"), where, "object.decomposition");
    d.allow_only({"resolution", "concavity", "max_pieces"});
    if (d.has("resolution")) s.decomposition.resolution = static_cast<int>(d.number("resolution"));
    if (d.has("concavity")) s.decomposition.concavity = d.number("concavity");
    if (d.has("max_pieces")) s.decomposition.max_pieces = static_cast<int>(d.number("max_pieces"));
    if (s.decomposition.resolution < 4 || s.decomposition.resolution > 128)
      d.fail("object.decomposition.resolution", "must be in [4, 128]");
    if (s.decomposition.max_pieces < 1) d.fail("object.decomposition.max_pieces", "must be at least 1");
    if (s.decomposition.concavity < 0) d.fail("object.decomposition.concavity", "must not be negative");
  }
  return s;
}

CameraSpec parse_camera(const json& j, const std::string& where, const std::string& context) {
  const Reader r(j, where, context);
  r.allow_only({"look_from", "look_at", "up"});
  CameraSpec c;
  if (!r.has("look_from") || !r.has("look_at")) r.fail(context, "needs \"look_from\" and \"look_at\"");
  c.look_from = r.vector("look_from", 3);
  c.look_at = r.vector("look_at", 3);
  if (r.has("up")) c.up = r.vector("up", 3);
  if ((c.look_at - c.look_from).norm() < 1e-6) r.fail(context, "looks from the point it looks at");
  if (c.up.norm() < 1e-9) r.fail(context + ".up", "must not be zero");
  return c;
}

}  // namespace

static Scene parse_scene_walk(const std::string& text, const std::string& where, const std::string& base_dir) {
  const json j = parse_json_input(text, where);
  const Reader r(j, where, "");
  r.allow_only({"object", "pose", "camera", "cameras", "table", "seed"});
  Scene s;
  s.path = where;
  if (!r.has("object")) r.fail("object", "is missing");
  s.object = parse_object(r.raw("object"), where, base_dir);

  if (r.has("pose")) {
    const Reader p(r.raw("pose"), where, "pose");
    p.allow_only({"p", "q"});
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    Eigen::Vector4d q(1, 0, 0, 0);
    if (p.has("p")) pos = p.vector("p", 3);
    if (p.has("q")) q = p.vector("q", 4);
    if (q.norm() < 1e-9) p.fail("pose.q", "is a zero quaternion");
    s.X_WO = make_pose(pos, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));  // normalised
  }

  if (r.has("camera") && r.has("cameras")) r.fail("camera", "and \"cameras\" are both given; give one");
  if (r.has("camera")) s.cameras.push_back(parse_camera(r.raw("camera"), where, "camera"));
  if (r.has("cameras")) {
    const json& cs = r.raw("cameras");
    if (!cs.is_array() || cs.empty()) r.fail("cameras", "must be a non-empty list");
    for (size_t i = 0; i < cs.size(); ++i)
      s.cameras.push_back(parse_camera(cs[i], where, "cameras[" + std::to_string(i) + "]"));
  }
  if (s.cameras.empty()) s.cameras.push_back(CameraSpec{});

  if (r.has("table")) {
    const Reader t(r.raw("table"), where, "table");
    t.allow_only({"size", "center", "thickness"});
    if (t.has("size")) s.table.size = t.vector("size", 2);
    if (t.has("center")) s.table.center = t.vector("center", 2);
    if (t.has("thickness")) s.table.thickness = t.number("thickness");
    if ((s.table.size.array() <= 0).any() || s.table.thickness <= 0)
      t.fail("table", "sizes must be positive");
  }
  if (r.has("seed")) {
    const json& v = r.raw("seed");
    if (!v.is_number_integer() || v.get<long long>() < 0) r.fail("seed", "must be a non-negative integer");
    s.seed = v.get<std::uint64_t>();
  }
  return s;
}

Scene parse_scene(const std::string& text, const std::string& where, const std::string& base_dir) {
  return interpret_json(where, [&] { return parse_scene_walk(text, where, base_dir); });
}

Scene load_scene(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path, "scene file not found");
  const std::string base = fs::absolute(path).parent_path().string();
  return parse_scene(read_file(path), path, base);
}

}  // namespace gengrasp::sim
