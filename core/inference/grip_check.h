// Does a grasp's squeeze press on the object from opposing sides? (beyond the
// paper, issue 16). Eq. 36 scores how well each link's pose matches its
// contact model, one link at a time; nothing in it asks whether the fingers,
// once they squeeze, push against each other through the object. Candidates
// whose links all push the same way (a hook over a flat face, a one-sided
// pinch) lift nothing, however well each link matches. The check: at the
// squeeze configuration, the links that have object points inside them
// press; each pushes from its centre towards those points; the grip opposes
// when two pressing links push against each other (their directions at more
// than acos(-min_opposition) apart). The object points are the visible ones
// and, since fingers that wrap an object press on its back, the visible ones
// mirrored to the unseen side (unseen_side.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"

namespace gengrasp {

struct GripParams {
  // Re-rank: among the best `candidates` by Eq. 36, those whose squeeze
  // opposes go first (each group keeps its Eq. 36 order). 0: off, the
  // default: on the validation split (A1, A4 on five demonstrations) nearly
  // every rank-1 candidate already "opposes" by this test (its pushes are
  // too coarse to tell a hold from a slip), and re-ranking the best 50 lifted
  // 8 and 2 of 16 against 8 and 3 without it.
  int candidates = 0;
  double min_opposition = 0.5;  // -cos of the angle between the two most opposed pushes
  int min_points = 2;           // object points inside a link for it to count as pressing
  bool mirror_unseen = true;    // also press on the visible points mirrored to the unseen side
};

struct GripAssessment {
  int pressing_links = 0;    // links with at least min_points object points inside at the squeeze
  double opposition = -1.0;  // max over pairs of pressing links of -cos(angle between their pushes)
  bool opposes = false;      // opposition >= min_opposition
};

// The grip of the hand at X_WH with joints q_squeeze against `object` (a
// query over the object's points). ws and scratch are the caller's workspace.
GripAssessment assess_grip(const HandModel& hand, const PenetrationQuery& object, const Pose& X_WH,
                           const Eigen::VectorXd& q_squeeze, const GripParams& params, HandWorkspace& ws,
                           PenetrationResult& scratch);

}  // namespace gengrasp
