// Which way a hand's palm faces and which chain is its thumb, found from its
// kinematics (`hand info`, teaching): any URDF hand, not only ones whose
// links are named for it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/hand/hand_model.h"

namespace gengrasp {

// A finger: one subtree below the wrist link with actuated joints.
struct FingerChain {
  std::string name;       // its first link (the child of the wrist)
  std::vector<int> links;  // the subtree, parents first
  std::vector<int> dofs;   // its actuated joints' indices into q
  int tip = -1;            // its deepest link
  Eigen::Vector3d closing_H = Eigen::Vector3d::Zero();  // tip motion as it starts to close, wrist frame [m]
};

struct HandStructure {
  std::vector<FingerChain> chains;
  int thumb = -1;           // index into chains, -1 when none stands out (one chain)
  bool thumb_named = false;  // found by its name ("thumb"), else as the chain closing against the others
  Eigen::Vector3d palm_normal_H = Eigen::Vector3d::UnitZ();  // unit, wrist frame: where the fingers close to
};

// Each chain's tip is moved from its open posture (every joint at 0, within its limits) a sixth
// of the way to its upper limits (as it starts to close); the palm faces the mean way the
// fingers' tips move (the thumb's left out), the thumb is the chain named so or, failing a
// name, the one whose tip moves most against the others'.
HandStructure hand_structure(const HandModel& hand);

// The middle of the wrist link's first shape (collision, else visual) in the wrist frame: where
// the palm is, for drawing its normal and placing it; the wrist's origin when it has no shape.
Eigen::Vector3d palm_centre_H(const HandModel& hand);

}  // namespace gengrasp
