// Generation (Sec. 6.2), simulated annealing (Eq. 34) and the optimiser's driver (optimiser.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <time.h>

#include "core/common/check.h"
#include "core/common/error.h"
#include "core/inference/optimiser.h"

namespace gengrasp::planning {

// CPU seconds used by this process so far (all its threads).
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Indices 0 .. n-1 ordered by key (ties by index).
std::vector<std::size_t> order_by(const std::vector<int>& key) {
  std::vector<std::size_t> order(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

// Chain indices ordered by grasp-view pair (then index): chains of one pair
// read the same query densities, so running them together keeps those in
// cache. Only the order of independent work changes, never a result.
std::vector<std::size_t> by_grasp_view(const std::vector<Chain>& chains) {
  std::vector<int> gv(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) gv[i] = chains[i].gv;
  return order_by(gv);
}

// Eq. 34 (log): log C^g(h_c) + sum_i log Q_l(i)(kin_i(h_w, h_c)).
// *log_c receives the first term.
double Optimiser::objective(const Chain& c, const Pose& X, const Eigen::VectorXd& q, Worker& w, double* log_c) const {
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  forward_kinematics_of(hand_, gv_joints_[static_cast<std::size_t>(c.gv)], X, q, w.ws);
  *log_c = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(q);
  double sum = *log_c;
  for (std::size_t k = 0; k < gv.links.size(); ++k) sum += (w.term[k] = link_term(gv, k, w));
  return sum;
}

// log Q_l(i)(kin_i(h)) of link k of the grasp-view pair for the pose in w.ws,
// floored (ExpertParams::log_query_floor).
double Optimiser::link_term(const GraspView& gv, std::size_t k, const Worker& w) const {
  const QueryDensity& qd = qds_[static_cast<std::size_t>(gv.prototypes[k])];
  const Pose& X_WL = w.ws.X_WL[static_cast<std::size_t>(gv.links[k])];
  double lq = p_.experts.log_query_floor;
  if (!qd.empty()) lq = std::max(lq, qd.index.log_pdf(X_WL.translation(), X_WL.linear()));
  return lq;
}

// The objective of an annealing proposal, or the proof that the Metropolis
// rule will reject it. The uniform draw u the rule would make is drawn ahead
// (on a copy of the chain's generator): the proposal is accepted only if
// L > objective + T log u. Each link term has an upper bound
// (QueryDensityIndex::log_pdf_bound at the link's new position); the terms
// are evaluated most likely to fall furthest below their bounds first (most
// proposals drop by several nats, and those links reveal it soonest); once the
// terms so far plus the bounds of the rest fall below that threshold, no
// value of the rest can change the decision, the rule's draw is consumed as
// it would have been, and false is returned. Otherwise *L is the objective,
// summed in the order objective() sums it, so the result is bit for bit the
// one full evaluation gives.
bool Optimiser::proposal_objective(Chain& c, const Pose& X, const Eigen::VectorXd& q, double temperature, Worker& w,
                                   double* log_c, double* L) const {
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  forward_kinematics_of(hand_, gv_joints_[static_cast<std::size_t>(c.gv)], X, q, w.ws);
  *log_c = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(q);
  const std::size_t n = gv.links.size();
  GENGRASP_CHECK(n <= w.term.size(), "a grasp view has more links than the workspace holds");
  const double floor = p_.experts.log_query_floor;
  double rest = 0.0;  // sum of the bounds of the terms not yet evaluated
  for (std::size_t k = 0; k < n; ++k) {
    const QueryDensity& qd = qds_[static_cast<std::size_t>(gv.prototypes[k])];
    const Eigen::Vector3d& p = w.ws.X_WL[static_cast<std::size_t>(gv.links[k])].translation();
    w.bound[k] = qd.empty() ? floor : std::max(floor, qd.index.log_pdf_bound(p));
    // Most likely to fall furthest below its bound first: the bound at the
    // new pose less the term at the current one.
    w.key[k] = w.bound[k] - c.terms[k];
    w.order[k] = static_cast<int>(k);
    rest += w.bound[k];
  }
  std::sort(w.order.begin(), w.order.begin() + static_cast<long>(n),
            [&](int i, int j) { return w.key[i] > w.key[j] || (w.key[i] == w.key[j] && i < j); });
  Rng peek = c.rng;
  const double u = peek.uniform();
  // A margin covers the rounding of these sums against objective()'s.
  const double threshold = p_.annealing.early_rejection
                               ? c.objective + temperature * std::log(u) - 1e-9 * (1.0 + std::abs(c.objective))
                               : -INFINITY;
  double known = *log_c;
  for (std::size_t i = 0; i < n; ++i) {
    if (known + rest < threshold) {
      ++w.early_rejections;
      c.rng = peek;
      return false;
    }
    const std::size_t k = static_cast<std::size_t>(w.order[i]);
    w.term[k] = link_term(gv, k, w);
    ++w.link_terms;
    known += w.term[k];
    rest -= w.bound[k];
  }
  double sum = *log_c;
  for (std::size_t k = 0; k < n; ++k) sum += w.term[k];
  *L = sum;
  return true;
}

// Sec. 6.2: a grasp-view pair, one of its links, a link pose from that link's
// query density, a hand configuration from C^g, the wrist by kinematics.
void Optimiser::generate(std::size_t j, Chain& c, Worker& w) const {
  c.rng = generation_stream(j);
  const Eigen::VectorXd& lo = hand_.lower_limits();
  const Eigen::VectorXd& hi = hand_.upper_limits();
  for (int attempt = 0; attempt < 64; ++attempt) {
    c.gv = static_cast<int>(c.rng.index(model_.grasp_views.size()));
    const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
    const std::size_t k = c.rng.index(gv.links.size());
    const QueryDensity& qd = qds_[static_cast<std::size_t>(gv.prototypes[k])];
    if (qd.empty()) continue;
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    qd.density.sample(c.rng, &p, &q, nullptr);
    c.seed_link = gv.links[k];
    c.q = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].sample(c.rng, &lo, &hi);
    c.X = wrist_pose_for_link(hand_, c.seed_link, make_pose(p, q), c.q, w.ws);
    c.objective = objective(c, c.X, c.q, w, &c.best_log_c);
    c.terms.assign(w.term.begin(), w.term.begin() + static_cast<long>(gv.links.size()));
    c.best_X = c.X, c.best_q = c.q, c.best_objective = c.objective;
    return;
  }
  c.gv = 0, c.q = Eigen::VectorXd::Zero(hand_.num_dof()), c.best_q = c.q, c.pruned = true, c.depth_known = true;
}

// One step of simulated annealing (Eq. 34): perturb the wrist and the joints,
// accept by the Metropolis rule; the chain keeps its best state.
void Optimiser::anneal_step(Chain& c, int step, Worker& w) const {
  if (c.pruned) return;
  const AnnealingParams& a = p_.annealing;
  const double frac = a.steps > 1 ? static_cast<double>(step - 1) / (a.steps - 1) : 1.0;
  const double s = 1.0 - (1.0 - a.final_scale) * frac;
  Pose X = c.X;
  X.translation() += Eigen::Vector3d(c.rng.normal(), c.rng.normal(), c.rng.normal()) * (a.position_step * s);
  const Eigen::Vector3d omega = Eigen::Vector3d(c.rng.normal(), c.rng.normal(), c.rng.normal()) * (a.rotation_step * s);
  if (omega.norm() > 0) X.linear() = X.linear() * Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  for (Eigen::Index i = 0; i < c.q.size(); ++i)
    w.q_prop[i] = std::clamp(c.q[i] + c.rng.normal() * a.joint_step * s, hand_.lower_limits()[i], hand_.upper_limits()[i]);
  double log_c, L;
  ++w.proposals;
  if (!proposal_objective(c, X, w.q_prop, a.temperature * s, w, &log_c, &L)) return;
  const double delta = L - c.objective;
  if (delta >= 0 || c.rng.uniform() < std::exp(delta / (a.temperature * s))) {
    c.X = X;
    c.q = w.q_prop;
    c.objective = L;
    std::copy(w.term.begin(), w.term.begin() + static_cast<long>(c.terms.size()), c.terms.begin());
    if (L > c.best_objective) c.best_X = X, c.best_q = c.q, c.best_objective = L, c.best_log_c = log_c;
  }
}

std::vector<RankedGrasp> Optimiser::run(PlanTiming* timing, PlanStats* stats, const PlanProgress& progress) {
  auto t0 = Clock::now();
  const double c0 = process_cpu_seconds();
  std::vector<Chain> chains(static_cast<std::size_t>(std::max(1, p_.initial_grasps)));
  // Generated in the order of their first grasp-view pair draw (see by_grasp_view).
  std::vector<int> first_gv(chains.size());
  for (std::size_t j = 0; j < chains.size(); ++j)
    first_gv[j] = static_cast<int>(generation_stream(j).index(model_.grasp_views.size()));
  const std::vector<std::size_t> order = order_by(first_gv);
  parallel_for(chains.size(), workers_, [&](std::size_t i, Worker& w) { generate(order[i], chains[order[i]], w); });
  if (timing) timing->generation = seconds_since(t0), timing->cpu_generation = process_cpu_seconds() - c0;
  if (stats) stats->generated = chains.size();
  if (progress) progress("generation: " + std::to_string(chains.size()) + " grasps in " + std::to_string(seconds_since(t0)) + " s");

  auto t1 = Clock::now();
  const double c1 = process_cpu_seconds();
  // Between two selection steps the chains do not interact: each runs the
  // whole segment at once (its state stays in cache), then all are ranked.
  const AnnealingParams& a = p_.annealing;
  std::vector<int> stops;
  for (int s : a.selection_steps)
    if (s >= 1 && s <= a.steps) stops.push_back(s);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  if (stops.empty() || stops.back() != a.steps) stops.push_back(a.steps);
  int first = 1;
  for (int stop : stops) {
    const std::vector<std::size_t> order = by_grasp_view(chains);
    // With progress to report, the segment in tenths (each chain draws from its own generator,
    // so the results are the same either way).
    const int length = stop - first + 1;
    const int chunk = progress ? std::max(1, (length + 9) / 10) : length;
    for (int from = first; from <= stop; from += chunk) {
      const int to = std::min(stop, from + chunk - 1);
      parallel_for(chains.size(), workers_, [&](std::size_t i, Worker& w) {
        for (int step = from; step <= to; ++step) anneal_step(chains[order[i]], step, w);
      }, 16);
      if (progress && to < stop)
        progress("annealing: step " + std::to_string(to) + " of " + std::to_string(a.steps) + ", " +
                 std::to_string(chains.size()) + " chains, " + std::to_string(seconds_since(t1)).substr(0, 5) + " s");
    }
    first = stop + 1;
    if (std::find(a.selection_steps.begin(), a.selection_steps.end(), stop) != a.selection_steps.end()) {
      const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(chains.size() * a.keep_fraction)));
      const auto ts = Clock::now();
      select(chains, keep);
      if (timing) timing->selection += seconds_since(ts);
    }
    // Within the longest step, where it is (it reads nothing back: results are the same).
    if (progress)
      progress("annealing: step " + std::to_string(stop) + " of " + std::to_string(a.steps) + ", " +
               std::to_string(chains.size()) + " chains, " + std::to_string(seconds_since(t1)).substr(0, 5) + " s");
  }
  const auto ts = Clock::now();
  select(chains, chains.size());
  if (timing) timing->selection += seconds_since(ts);
  std::vector<RankedGrasp> out;
  std::size_t pruned = 0;
  // The best candidates_out, then (in the same order, so ranks stay those of
  // the likelihood) the best of each demonstration that has fewer than
  // candidates_per_demonstration among them: a later check in physics can
  // then try grasp types the likelihood ranks low.
  // Reserve grasp-view pairs (reserve_max_contacts) come after all others: the best
  // reserve_candidates of them, flagged.
  std::map<std::string, int> per_demo;
  std::vector<const Chain*> reserve;
  for (const Chain& c : chains) {
    if (c.pruned) {
      ++pruned;
      continue;
    }
    if (is_reserve(c)) {
      reserve.push_back(&c);
      continue;
    }
    const std::string& demo = demonstration_of(c);
    if (static_cast<int>(out.size()) >= p_.candidates_out && per_demo[demo] >= p_.candidates_per_demonstration) continue;
    ++per_demo[demo];
    out.push_back(describe(c, workers_[0]));
    out.back().rank = static_cast<int>(out.size());
  }
  for (std::size_t i = 0; i < reserve.size() && static_cast<int>(i) < p_.reserve_candidates; ++i) {
    out.push_back(describe(*reserve[i], workers_[0]));
    out.back().rank = static_cast<int>(out.size());
    out.back().reserve = true;
  }
  if (timing) timing->optimisation = seconds_since(t1), timing->cpu_optimisation = process_cpu_seconds() - c1;
  if (stats) {
    stats->table_pruned = pruned;
    for (const Worker& w : workers_)
      stats->proposals += w.proposals, stats->early_rejections += w.early_rejections, stats->link_terms += w.link_terms;
  }
  return out;
}

}  // namespace gengrasp::planning
