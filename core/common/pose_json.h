// Poses in JSON files: {"p": [x, y, z], "q": [w, x, y, z]}, the one form every file of the
// project uses (demonstrations, GRASPS.json, teaching specs, trial records, approvals).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/common/pose.h"

namespace gengrasp {

// {"p": [x, y, z], "q": [w, x, y, z]} with w >= 0.
nlohmann::json pose_to_json(const Pose& X);

// Every position read from a file lies within this many metres of the origin in each axis (issue
// 19: a camera at 1e300 m reached the view preparation). Readers with a workspace bound tighter.
constexpr double kMaxPoseCoordinate = 1000.0;

// Parses {"p": [x, y, z], "q": [w, x, y, z]}. `where` prefixes every message and should name
// the file and the field, e.g. "demo.json: trajectory[2].wrist". Throws InputError when a
// member is missing, not a number, not finite, a coordinate of p beyond kMaxPoseCoordinate, or
// the quaternion is not unit (within 1e-3).
Pose pose_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace gengrasp
