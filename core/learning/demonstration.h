// A demonstrated grasp: the hand, the object, the trajectory from approach to
// grasp and the views (point clouds with camera poses) recorded at the grasp.
//
// Stored as a folder holding `demonstration.json` beside the view clouds:
//   {
//     "format": "gengrasp-demonstration", "version": 1,
//     "name": "handle-mug",
//     "hand": {"urdf": "../../hands/five_finger/five_finger.urdf", "hash": "<fnv1a64 of the URDF>",
//              "wrist_link": "palm"},
//     "object": {"name": "mug", "pose": {"p": [x,y,z], "q": [w,x,y,z]}},
//     "trajectory": [{"wrist": {"p": [...], "q": [...]}, "joints": {"NAME": rad, ...}}, ...],
//     "approach_index": 0,          // h^t: a waypoint shortly before contact
//     "views": [{"cloud": "view0.pcd", "camera": {"p": [...], "q": [...]}}, ...]
//   }
// The last waypoint is the grasp h^g. Paths are relative to the folder.
// Joint values are keyed by actuated joint name; unnamed joints are 0.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp {

struct Waypoint {
  Pose X_WH = Pose::Identity();           // wrist (hand root link) in world
  std::map<std::string, double> joints;   // actuated joint values by name
};

struct DemonstrationView {
  std::string cloud_path;                 // absolute after loading
  std::optional<Pose> X_WC;               // camera in world; else the cloud's own viewpoint
};

struct Demonstration {
  static constexpr int kVersion = 1;
  std::string name;
  std::string folder;                     // absolute folder of demonstration.json
  std::string hand_urdf;                  // absolute path
  std::string hand_hash;                  // content hash recorded when taught ("" = unchecked)
  std::string wrist_link;                 // "" = the URDF's root
  std::string object_name;
  std::optional<Pose> X_WO;               // object pose when taught, if known
  std::vector<Waypoint> trajectory;       // approach ... grasp (last)
  int approach_index = 0;                 // index of h^t in trajectory
  std::vector<DemonstrationView> views;

  const Waypoint& grasp() const { return trajectory.back(); }
  const Waypoint& approach() const { return trajectory[static_cast<size_t>(approach_index)]; }
};

// Loads `path` (a demonstration.json or the folder holding one). Throws
// InputError naming the file and the field when anything is missing or wrong,
// including a hand file whose content no longer matches the recorded hash.
Demonstration load_demonstration(const std::string& path);

// Writes demonstration.json into demo.folder atomically; paths are stored
// relative to the folder when they lie below it or beside it.
void save_demonstration(const Demonstration& demo);

// All demonstrations in the sub-folders of `dir` (sorted by folder name).
std::vector<Demonstration> load_demonstrations(const std::string& dir);

}  // namespace gengrasp
