#include "core/inference/grip_check.h"

#include <algorithm>

namespace gengrasp {

GripAssessment assess_grip(const HandModel& hand, const PenetrationQuery& object, const Pose& X_WH,
                           const Eigen::VectorXd& q_squeeze, const GripParams& params, HandWorkspace& ws,
                           PenetrationResult& scratch) {
  forward_kinematics(hand, X_WH, q_squeeze, ws);
  object.evaluate(ws, scratch);
  GripAssessment a;
  const std::size_t n = scratch.link_points.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (scratch.link_points[i] < params.min_points || scratch.link_push_W[i].isZero()) continue;
    ++a.pressing_links;
    for (std::size_t j = 0; j < i; ++j) {
      if (scratch.link_points[j] < params.min_points || scratch.link_push_W[j].isZero()) continue;
      a.opposition = std::max(a.opposition, -scratch.link_push_W[i].dot(scratch.link_push_W[j]));
    }
  }
  a.opposes = a.pressing_links >= 2 && a.opposition >= params.min_opposition;
  return a;
}

}  // namespace gengrasp
