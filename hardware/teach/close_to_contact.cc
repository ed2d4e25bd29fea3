#include "hardware/teach/close_to_contact.h"

#include <algorithm>

#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"

namespace gengrasp {

namespace {
// Links below joint j (its child and all descendants).
std::vector<int> links_below(const HandModel& hand, int joint) {
  std::vector<int> out, stack = {hand.joint(joint).child_link};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    out.push_back(l);
    for (int c : hand.link(l).children) stack.push_back(c);
  }
  return out;
}
}  // namespace

CloseResult close_to_contact(const HandModel& hand, const Pose& X_WH, const Eigen::VectorXd& open,
                             const Eigen::VectorXd& closed, const std::vector<Eigen::Vector3d>& p_WO,
                             const CloseParams& params) {
  const int n = hand.num_dof();
  CloseResult r;
  r.q = clamp_to_limits(hand, open);
  r.progress.assign(static_cast<size_t>(n), 0.0);
  const PenetrationQuery query(hand, p_WO);
  PenetrationResult pen = query.make_result();
  HandWorkspace ws = make_workspace(hand);
  // Contact-link slot of every link in PenetrationResult (-1 when not a contact link).
  std::vector<int> slot(static_cast<size_t>(hand.num_links()), -1);
  for (size_t k = 0; k < hand.contact_links().size(); ++k) slot[static_cast<size_t>(hand.contact_links()[k])] = static_cast<int>(k);
  std::vector<std::vector<int>> below(static_cast<size_t>(n));
  for (int d = 0; d < n; ++d) below[static_cast<size_t>(d)] = links_below(hand, hand.dof_joints()[static_cast<size_t>(d)]);
  std::vector<char> moving(static_cast<size_t>(n), 1);
  const auto touching = [&](int d) {
    for (int l : below[static_cast<size_t>(d)]) {
      const int s = slot[static_cast<size_t>(l)];
      if (s >= 0 && pen.link_depth[static_cast<size_t>(s)] >= params.contact_depth) return true;
    }
    return false;
  };
  for (int step = 1; step <= params.steps; ++step) {
    const double a = static_cast<double>(step) / params.steps;
    Eigen::VectorXd trial = r.q;
    for (int d = 0; d < n; ++d)
      if (moving[static_cast<size_t>(d)]) trial[d] = open[d] + a * (closed[d] - open[d]);
    trial = clamp_to_limits(hand, trial);
    forward_kinematics(hand, X_WH, trial, ws);
    query.evaluate(ws, pen);
    bool any = false;
    for (int d = 0; d < n; ++d) {
      if (!moving[static_cast<size_t>(d)]) continue;
      if (touching(d)) {
        moving[static_cast<size_t>(d)] = 0;  // this dof's links touch: keep the last free value
      } else {
        r.q[d] = trial[d];
        r.progress[static_cast<size_t>(d)] = a;
        any = true;
      }
    }
    if (!any) break;
  }
  forward_kinematics(hand, X_WH, r.q, ws);
  query.evaluate(ws, pen);
  for (size_t k = 0; k < hand.contact_links().size(); ++k)
    if (pen.link_depth[k] > 0.0) r.touching_links.push_back(hand.contact_links()[k]);
  return r;
}

}  // namespace gengrasp
