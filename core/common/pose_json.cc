#include "core/common/pose_json.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gengrasp {

using nlohmann::json;

json pose_to_json(const Pose& X) {
  const auto a = pose_to_array(X);
  return {{"p", {a[0], a[1], a[2]}}, {"q", {a[3], a[4], a[5], a[6]}}};
}

namespace {

// Reads `n` finite numbers from j[key] into out; `where` names the pose.
void read_numbers(const json& j, const char* key, size_t n, const char* form, const std::string& where,
                  double* out) {
  if (!j.contains(key)) throw InputError(where + ": missing \"" + key + "\" (expected " + form + ")");
  const json& a = j.at(key);
  if (!a.is_array() || a.size() != n) throw InputError(where + "." + key + ": must be " + form);
  for (size_t i = 0; i < n; ++i) {
    if (!a[i].is_number()) throw InputError(where + "." + key + ": must hold numbers");
    out[i] = a[i].get<double>();
    if (!std::isfinite(out[i])) throw InputError(where + "." + key + ": holds a value that is not finite");
  }
}

}  // namespace

Pose pose_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected {\"p\": [x, y, z], \"q\": [w, x, y, z]}");
  double v[7];
  read_numbers(j, "p", 3, "[x, y, z]", where, v);
  read_numbers(j, "q", 4, "[w, x, y, z]", where, v + 3);
  for (int i = 0; i < 3; ++i)
    if (std::abs(v[i]) > kMaxPoseCoordinate) {
      char text[160];
      std::snprintf(text, sizeof text, ".p: coordinate %.6g m is out of range (within %g m of the origin)", v[i],
                    kMaxPoseCoordinate);
      throw InputError(where + text);
    }
  const double n = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::abs(n - 1.0) > 1e-3)
    throw InputError(where + ".q: not a unit quaternion (norm " + std::to_string(n) + ")");
  return make_pose(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
}

}  // namespace gengrasp
