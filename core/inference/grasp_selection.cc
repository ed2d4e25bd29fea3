// Selection by Eq. 36 and the description of a ranked grasp (optimiser.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <time.h>

#include "core/common/error.h"
#include "core/inference/optimiser.h"

namespace gengrasp::planning {

// Selection (Sec. 6.4): keeps the `keep` best chains by Eq. 36, table-pruned
// ones last, ties by position. The collision expert's path check is the
// costly part, so chains are checked best bound first (score_bound), in
// batches, until `keep` checked chains score strictly above every unchecked
// chain's bound: the kept list is then exactly the one checking all would give.
// Once `keep` chains are scored, the keep-th best score so far is a floor the
// final one can only rise above, so later checks stop as soon as a chain is
// sure to score below it (evaluate_path's cut).
void Optimiser::select(std::vector<Chain>& chains, std::size_t keep) {
  const std::size_t n = chains.size();
  std::vector<double> bound(n);
  for (std::size_t i = 0; i < n; ++i) bound[i] = score_bound(chains[i]);
  std::vector<std::size_t> by_bound(n);
  std::iota(by_bound.begin(), by_bound.end(), 0);
  std::stable_sort(by_bound.begin(), by_bound.end(), [&](std::size_t a, std::size_t b) { return bound[a] > bound[b]; });
  std::vector<std::size_t> checked;
  std::vector<double> scores;
  std::size_t done = 0;
  double cut = -INFINITY;
  while (done < n) {
    const std::size_t batch = std::min(n - done, done == 0 ? keep + 16 : keep / 4 + 16);
    parallel_for(batch, workers_, [&](std::size_t i, Worker& w) { evaluate_path(chains[by_bound[done + i]], w, false, cut); });
    for (std::size_t i = done; i < done + batch; ++i) checked.push_back(by_bound[i]);
    done += batch;
    if (done == n) break;
    const double next = bound[by_bound[done]];
    scores.clear();
    for (std::size_t i : checked)
      if (!chains[i].pruned && chains[i].depth_known) scores.push_back(chains[i].score);
    const std::size_t settled = static_cast<std::size_t>(std::count_if(scores.begin(), scores.end(), [&](double s) { return s > next; }));
    if (settled >= keep) break;
    if (scores.size() >= keep) {
      std::nth_element(scores.begin(), scores.begin() + static_cast<long>(keep - 1), scores.end(), std::greater<double>());
      cut = scores[keep - 1];
    }
  }
  std::sort(checked.begin(), checked.end());
  // Too few unpruned chains: pruned ones fill the selection, ranked by their scores.
  std::size_t unpruned = 0;
  for (std::size_t i : checked) unpruned += !chains[i].pruned;
  if (unpruned < keep)
    parallel_for(checked.size(), workers_, [&](std::size_t k, Worker& w) { evaluate_path(chains[checked[k]], w, true); });
  std::stable_sort(checked.begin(), checked.end(), [&](std::size_t a, std::size_t b) {
    if (chains[a].pruned != chains[b].pruned) return !chains[a].pruned;
    return chains[a].score > chains[b].score;
  });
  std::vector<Chain> kept;
  kept.reserve(std::min(keep, checked.size()));
  for (std::size_t k = 0; k < checked.size() && kept.size() < keep; ++k) kept.push_back(std::move(chains[checked[k]]));
  chains = std::move(kept);
}

RankedGrasp Optimiser::describe(const Chain& c, Worker& w) const {
  RankedGrasp g;
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  g.grasp_view = c.gv;
  g.seed_link = c.seed_link;
  g.demonstration = demonstration_of(c);
  g.X_WH = c.best_X;
  g.q = c.best_q;
  g.log_hand_config = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(c.best_q);
  forward_kinematics(hand_, c.best_X, c.best_q, w.ws);
  for (std::size_t k = 0; k < gv.links.size(); ++k) {
    const double lq = link_term(gv, k, w);
    g.links.push_back({gv.links[k], gv.prototypes[k], lq});
    g.log_query += lq;
  }
  g.log_collision = c.log_collision;
  g.max_penetration = c.depth;
  g.query_exponent = static_cast<double>(n_max_) / static_cast<double>(std::max<std::size_t>(1, gv.links.size()));
  g.log_likelihood = normalised_log_likelihood(g.log_collision, g.log_hand_config, g.log_query, n_max_,
                                               static_cast<int>(gv.links.size()));
  // The reach-to-grasp trajectory: pre-grasp (back along the demonstrated
  // approach, fingers at the approach shape), grasp, squeeze (Eq. 25, gamma < 0).
  const Eigen::VectorXd& dq = approach_delta(gv.grasp);
  const Eigen::VectorXd& lo = hand_.lower_limits();
  const Eigen::VectorXd& hi = hand_.upper_limits();
  TrajectoryPoint pre{"pregrasp", c.best_X * model_.approach_offsets[static_cast<std::size_t>(gv.grasp)],
                      (c.best_q + dq).cwiseMax(lo).cwiseMin(hi)};
  TrajectoryPoint grasp{"grasp", c.best_X, c.best_q};
  TrajectoryPoint squeeze{"squeeze", c.best_X, squeeze_configuration(hand_, c.best_q, dq, p_.experts.squeeze_gamma)};
  g.trajectory = {pre, grasp, squeeze};
  return g;
}

}  // namespace gengrasp::planning
