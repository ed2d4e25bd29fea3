// Scene files: a table, one object, its pose, the camera pose(s) and a seed.
//
// JSON, all lengths in metres, quaternions (w, x, y, z). Relative paths are
// taken from the folder of the file that holds them. Unknown keys are errors
// (they are usually typos). Full form, with defaults:
//
//   {
//     "object": {                       // or a string: path of an object file
//       "mesh": "mug.obj",              // visual mesh, OBJ/STL/PLY ...
//       "collision": "mug_pieces.stl",  // ... optional: file(s) of convex pieces,
//                                       //     a string or a list; each file is split
//                                       //     into its connected pieces, one geom each;
//                                       //     without it the (watertight) mesh gets a
//                                       //     convex decomposition
//       "procedural": "mug",            // ... or a procedural object by name
//       "params": {"radius": 0.05},     //     overriding its default sizes
//       "scale": 1.0,                   // number or [sx, sy, sz]: mesh units to metres
//       "mass": 0.118,                  // kg; or "density" in kg/m^3; default: the
//                                       //     procedural object's mass, else 500 kg/m^3
//       "friction": [0.6, 0.02, 0.0001],// sliding, torsional, rolling
//       "name": "mug",                  // default: the mesh file's stem / procedural name
//       "decomposition": {"resolution": 32, "concavity": 0.1, "max_pieces": 64}
//     },
//     "pose": {"p": [0, 0, 0], "q": [1, 0, 0, 0]},  // object frame in the world, before
//                                       //     settling; q is normalised (must be non-zero)
//     "camera": {"look_from": [0.6, 0, 0.45], "look_at": [0, 0, 0.05], "up": [0, 0, 1]},
//     "cameras": [ {...}, {...} ],      // several viewpoints instead of "camera"
//     "table": {"size": [1.2, 0.8], "center": [0, 0], "thickness": 0.04},
//     "seed": 7                         // default 0
//   }
//
// An object file holds the "object" value of a scene (an object, not a string).
// The world is z up with the table top at z = 0; the object is dropped from its
// pose and settled by physics before it is seen (settle.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "hardware/sim/objects/object_model.h"

namespace gengrasp::sim {

struct CameraSpec {
  Eigen::Vector3d look_from = Eigen::Vector3d(0.6, 0.0, 0.45);
  Eigen::Vector3d look_at = Eigen::Vector3d(0.0, 0.0, 0.05);
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Camera pose in the world: optical frame, z forward, x right, y down.
  Pose X_WC() const { return gengrasp::look_at(look_from, look_at, up); }
};

struct TableSpec {
  Eigen::Vector2d size = Eigen::Vector2d(1.2, 0.8);  // x, y extent of the top
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // x, y of the top's centre
  double thickness = 0.04;                           // the top spans z in [-thickness, 0]
};

struct Scene {
  std::string path;         // the scene file ("" when parsed from text)
  ObjectSpec object;
  Pose X_WO = Pose::Identity();  // object pose before settling
  std::vector<CameraSpec> cameras;
  TableSpec table;
  std::uint64_t seed = 0;
};

// Reads and validates a scene file. Throws InputError naming the file (and
// the key) for a missing file, bad JSON, a wrong type, an unknown key, a
// missing object, a zero quaternion, an unknown procedural name, a missing
// mesh file or a non-positive mass.
Scene load_scene(const std::string& path);

// Parses scene text; relative paths are resolved against `base_dir` and
// messages name `where`.
Scene parse_scene(const std::string& text, const std::string& where, const std::string& base_dir);

}  // namespace gengrasp::sim
