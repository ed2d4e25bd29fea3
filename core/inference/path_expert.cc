// The collision expert over the reach-to-grasp motion (Eq. 35) and the table check (optimiser.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <time.h>

#include "core/common/error.h"
#include "core/inference/optimiser.h"

namespace gengrasp::planning {

// The soft collision expert of Eq. 35 over the reach-to-grasp motion of the
// chain's best state, and the table check: sets pruned, and depth,
// log_collision and the Eq. 36 score, unless the motion hits the table and
// !depth_if_pruned, or an unpruned chain's score is sure to fall below `cut`
// (then depth_known = false and score = -inf).
//
// The configurations checked are those the hand runs through
// (hardware/motion/motion.h). Open reach: the wrist at path_samples points from the
// pre-grasp to the grasp pose with the fingers at the pre-shape, then
// shape_samples finger configurations between the pre-shape and the grasp at
// the grasp pose. Blended: the wrist and the fingers together. With
// check_squeeze, the squeeze configuration against the table too (not
// against the object's points: the squeeze presses into the object by design).
void Optimiser::evaluate_path(Chain& c, Worker& w, bool depth_if_pruned, double cut) const {
  if (c.pruned && (c.depth_known || !depth_if_pruned)) return;
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  const Pose X_pre = c.best_X * model_.approach_offsets[static_cast<std::size_t>(gv.grasp)];
  const Eigen::VectorXd& dq = approach_delta(gv.grasp);
  const ExpertParams& e = p_.experts;
  const int S = std::max(2, e.path_samples);
  const int shaping = e.open_reach ? std::max(0, e.shape_samples) : 0;
  const Eigen::Quaterniond q0(X_pre.rotation()), q1(c.best_X.rotation());
  const Eigen::VectorXd& lo = hand_.lower_limits();
  const Eigen::VectorXd& hi = hand_.upper_limits();
  // Configuration k: 0 the grasp itself (the hand is closest to the object
  // there), 1..P the wrist path from the pre-grasp (to the grasp pose with
  // the fingers open; blended, the grasp is k = 0), then the shaping at the
  // grasp pose; the squeeze last (table only).
  const int P = e.open_reach ? S : S - 1;
  const int n_checks = 1 + P + shaping + (e.check_squeeze ? 1 : 0);
  auto at = [&](int k) {
    if (k == 0) {
      w.q_path = c.best_q;
      return c.best_X;
    }
    if (k > P + shaping) {  // the squeeze
      for (Eigen::Index i = 0; i < c.best_q.size(); ++i)
        w.q_path[i] = std::clamp(c.best_q[i] + e.squeeze_gamma * dq[i], lo[i], hi[i]);
      return c.best_X;
    }
    if (k > P) {  // shaping: fingers from the pre-shape towards the grasp
      const double beta = static_cast<double>(k - P) / (shaping + 1);
      for (Eigen::Index i = 0; i < c.best_q.size(); ++i)
        w.q_path[i] = std::clamp(c.best_q[i] + (1 - beta) * dq[i], lo[i], hi[i]);
      return c.best_X;
    }
    const double alpha = static_cast<double>(k - 1) / (S - 1);
    Pose X = Pose::Identity();
    X.linear() = q0.slerp(alpha, q1).toRotationMatrix();
    X.translation() = (1 - alpha) * X_pre.translation() + alpha * c.best_X.translation();
    const double open = e.open_reach ? 1.0 : 1 - alpha;
    for (Eigen::Index i = 0; i < c.best_q.size(); ++i)
      w.q_path[i] = std::clamp(c.best_q[i] + open * dq[i], lo[i], hi[i]);
    return X;
  };
  c.depth_known = false;
  c.score = -INFINITY;
  const int n_links = static_cast<int>(gv.links.size());
  auto score_at = [&](double d) {
    return normalised_log_likelihood(log_collision_expert(d, e), c.best_log_c, c.best_objective - c.best_log_c,
                                     n_max_, n_links);
  };
  // The depth beyond which the score is below `cut` (the search may stop there).
  double give_up = INFINITY;
  if (!c.pruned && std::isfinite(cut)) {
    const double room = score_at(0.0) - cut;  // > 0, or the bound would have cut the chain
    give_up = room > 0 ? e.collision_scale * std::log1p(room / e.collision_weight) : 0.0;
  }
  // One pass, one forward kinematics per configuration for the table and the
  // depth. A pruned chain needs no depth unless too few chains are left
  // unpruned to fill a selection. Once the deepest penetration so far puts the
  // score below `cut`, the rest cannot lift it back: the check stops (score and
  // depth known stay unset, and the rest of the motion is not checked against
  // the table either: a finite cut means `keep` chains already score above
  // it, so select() drops this one whether it is pruned or not).
  double depth = 0.0;
  for (int k = 0; k < n_checks; ++k) {
    const Pose X = at(k);
    forward_kinematics(hand_, X, w.q_path, w.ws);
    const bool squeeze = k > P + shaping;
    const double clearance = squeeze ? 0.0 : e.table_clearance;
    if (!c.pruned && has_table_ && collision_.table_collision(w.ws, X_PW_, clearance)) {
      c.pruned = true;
      if (!depth_if_pruned) return;
    }
    if (squeeze) break;
    bool complete = true;
    depth = penetration_.deepest(w.ws, depth, c.pruned ? INFINITY : give_up, &complete);
    if (!c.pruned && score_at(depth) < cut) return;
    // Stopped at give_up but (by rounding) not below the cut: search this configuration in full.
    if (!complete) depth = penetration_.deepest(w.ws, depth, INFINITY, &complete);
  }
  c.depth = depth;
  c.depth_known = true;
  c.log_collision = log_collision_expert(depth, e);
  c.score = score_at(depth);
}

// Eq. 36 with L_W = 1: an upper bound on the chain's score, since log L_W <= 0
// (and the sum is monotone under rounding, so the bound holds in floating point).
double Optimiser::score_bound(const Chain& c) const {
  if (c.pruned) return -INFINITY;
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  return normalised_log_likelihood(0.0, c.best_log_c, c.best_objective - c.best_log_c, n_max_,
                                   static_cast<int>(gv.links.size()));
}

}  // namespace gengrasp::planning
