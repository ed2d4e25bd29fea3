// Closing a hand onto an object until its links touch: how a taught grasp
// finds its contact configuration h^g from a pre-shape (used by `sim teach`).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"

namespace gengrasp {

struct CloseParams {
  int steps = 100;            // increments from the pre-shape to the closed shape
  double contact_depth = 0.002;  // m: a link this deep in the object's points has contact
};

struct CloseResult {
  Eigen::VectorXd q;              // the contact configuration
  std::vector<int> touching_links;  // links in contact at the end
  std::vector<double> progress;   // per dof: fraction of the way it closed (1 = never touched)
};

// Moves every dof from `open` towards `closed` in equal increments; a dof stops
// when any link below its joint reaches `contact_depth` inside the object's
// points (p_WO, world frame), so each finger stops at its own first contact.
// The wrist stays at X_WH. Joint values are clamped to the limits.
CloseResult close_to_contact(const HandModel& hand, const Pose& X_WH, const Eigen::VectorXd& open,
                             const Eigen::VectorXd& closed, const std::vector<Eigen::Vector3d>& p_WO,
                             const CloseParams& params = {});

}  // namespace gengrasp
