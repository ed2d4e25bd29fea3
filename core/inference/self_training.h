// Autonomous training (Kopicki 2019, Sec. 7, Exp. 3): a grasp the program generated itself that
// then succeeded becomes a training example like a demonstration, with the single view it was
// planned from and the trajectory it executed (pre-grasp as the approach h^t, grasp as h^g).
#pragma once

#include <string>

#include "core/hand/hand_model.h"
#include "core/inference/ranked_grasp.h"
#include "core/learning/demonstration.h"

namespace gengrasp {

struct SelfDemonstrationSource {
  std::string name;         // demonstration name, e.g. "self-bottle"
  std::string folder;       // absolute folder the demonstration will live in
  std::string view_path;    // the view the grasp was planned from (a cloud file in or beside folder)
  Pose X_WC = Pose::Identity();  // its camera pose
  std::string object_name;  // what was grasped, for the record
};

// The demonstration of a successful self-generated grasp. The trajectory is the candidate's
// pre-grasp and grasp waypoints (the squeeze is not a waypoint: learning extrapolates it).
// Save it with save_demonstration once the view file is in place.
Demonstration demonstration_from_grasp(const RankedGrasp& grasp, const HandModel& hand,
                                       const SelfDemonstrationSource& source);

}  // namespace gengrasp
