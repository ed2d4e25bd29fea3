#include "core/common/parallel.h"
#include "core/inference/planner.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>

#include <time.h>

#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/common/stopwatch.h"
#include "core/density/object_view_model.h"
#include "core/hand/collision.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"
#include "core/inference/unseen_side.h"

namespace gengrasp {

PlanParams::PlanParams() { prep.voxel_size = 0.003; }

double normalised_log_likelihood(double log_collision, double log_hand_config, double log_query,
                                 int n_max, int n_gm) {
  const double exponent = n_gm > 0 ? static_cast<double>(n_max) / n_gm : 1.0;
  return log_collision + log_hand_config + exponent * log_query;  // Eq. 36
}

double log_collision_expert(double depth, const ExpertParams& p) {
  return -p.collision_weight * (std::exp(std::max(0.0, depth) / p.collision_scale) - 1.0);
}

namespace {

using Clock = SteadyClock;
// CPU seconds used by this process so far (all its threads).
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int thread_count(int requested, std::size_t work) { return parallel::worker_count(requested, work); }

// Items handed out in blocks of `block` to whichever thread is free: which
// thread does which item never changes a result, because every item carries
// its own random stream and each thread its own workspace.
template <class Worker, class F>
void parallel_for(std::size_t n, std::vector<Worker>& workers, F&& f, std::size_t block = 64) {
  parallel::for_each_index(n, static_cast<int>(workers.size()), [&](std::size_t i, std::size_t t) { f(i, workers[t]); },
                           block);
}

struct Chain {
  int gv = -1, seed_link = -1;
  Pose X = Pose::Identity(), best_X = Pose::Identity();
  Eigen::VectorXd q, best_q;
  double objective = -INFINITY, best_objective = -INFINITY;
  double best_log_c = 0.0;   // log C^g(best_q), the hand-configuration part of best_objective
  double score = -INFINITY;  // Eq. 36 at the last selection
  double depth = 0.0, log_collision = 0.0;
  bool pruned = false;        // the path hits the table (or generation failed)
  bool depth_known = false;   // depth, log_collision and score are those of the current best state
  std::vector<float> terms;  // the current state's link terms (only to order proposal_objective's work)
  Rng rng;
};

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

struct Worker {
  HandWorkspace ws;
  Eigen::VectorXd q_prop, q_path;
  // Per link of a grasp-view pair: bound, term and evaluation order (proposal_objective).
  std::vector<double> bound, term, key;
  std::vector<int> order;
  std::size_t proposals = 0, early_rejections = 0, link_terms = 0;
};

class Optimiser {
 public:
  Optimiser(const InferenceInputs& in, const PlanParams& p)
      : in_(in), p_(p), model_(*in.model), hand_(*in.hand), qds_(*in.query_densities),
        penetration_(hand_, in.object_points), collision_(hand_) {
    for (const auto& gv : model_.grasp_views) n_max_ = std::max(n_max_, static_cast<int>(gv.links.size()));
    for (const auto& h : model_.hand_configs) approach_delta_.push_back(h.approach() - h.grasp());
    for (const auto& gv : model_.grasp_views) gv_joints_.push_back(joints_placing(hand_, gv.links));
    if (in.table) {
      // Frame P with the table plane as z = 0 and +z on the side the view keeps (towards the camera, or along --up).
      const Eigen::Vector3d n = in.table->coefficients.head<3>();
      const Eigen::Vector3d o = -in.table->coefficients[3] * n;
      Eigen::Matrix3d R;
      R.col(2) = n;
      R.col(0) = n.unitOrthogonal();
      R.col(1) = n.cross(R.col(0));
      Pose X_WP = Pose::Identity();
      X_WP.linear() = R;
      X_WP.translation() = o;
      X_PW_ = X_WP.inverse();
      has_table_ = true;
    }
    workers_.resize(static_cast<std::size_t>(thread_count(p.threads, 1 << 20)));
    for (auto& w : workers_) {
      w.ws = make_workspace(hand_);
      w.q_prop = Eigen::VectorXd::Zero(hand_.num_dof());
      w.q_path = Eigen::VectorXd::Zero(hand_.num_dof());
      w.bound.assign(static_cast<std::size_t>(n_max_), 0.0);
      w.term.assign(static_cast<std::size_t>(n_max_), 0.0);
      w.key.assign(static_cast<std::size_t>(n_max_), 0.0);
      w.order.assign(static_cast<std::size_t>(n_max_), 0);
    }
  }

  std::vector<RankedGrasp> run(PlanTiming* timing, PlanStats* stats, const PlanProgress& progress);
  RankedGrasp evaluate(int grasp_view, const Pose& X_WH, const Eigen::VectorXd& q, bool* table) {
    Chain c;
    c.gv = grasp_view;
    c.X = c.best_X = X_WH;
    c.q = c.best_q = q;
    c.objective = c.best_objective = objective(c, X_WH, q, workers_[0], &c.best_log_c);
    evaluate_path(c, workers_[0], true);
    if (table) *table = c.pruned;
    return describe(c, workers_[0]);
  }

 private:
  double objective(const Chain& c, const Pose& X, const Eigen::VectorXd& q, Worker& w, double* log_c) const;
  bool proposal_objective(Chain& c, const Pose& X, const Eigen::VectorXd& q, double temperature, Worker& w,
                          double* log_c, double* L) const;
  double link_term(const GraspView& gv, std::size_t k, const Worker& w) const;
  void generate(std::size_t j, Chain& c, Worker& w) const;
  Rng generation_stream(std::size_t j) const { return Rng::stream(p_.seed ^ 0x6E6572617465ULL, j); }
  void anneal_step(Chain& c, int step, Worker& w) const;
  void evaluate_path(Chain& c, Worker& w, bool depth_if_pruned, double cut = -INFINITY) const;
  double score_bound(const Chain& c) const;
  void select(std::vector<Chain>& chains, std::size_t keep);
  RankedGrasp describe(const Chain& c, Worker& w) const;
  // The name of the demonstration a chain's grasp-view pair came from ("" if unnamed).
  const std::string& demonstration_of(const Chain& c) const {
    static const std::string none;
    const std::string* name = model_.demonstration_name(model_.grasp_views[static_cast<std::size_t>(c.gv)].grasp);
    return name ? *name : none;
  }
  const Eigen::VectorXd& approach_delta(int grasp) const { return approach_delta_[static_cast<std::size_t>(grasp)]; }

  const InferenceInputs& in_;
  const PlanParams& p_;
  const GraspModel& model_;
  const HandModel& hand_;
  const std::vector<QueryDensity>& qds_;
  PenetrationQuery penetration_;
  HandCollision collision_;
  std::vector<Worker> workers_;
  std::vector<Eigen::VectorXd> approach_delta_;  // per grasp: h^t - h^g
  std::vector<std::vector<int>> gv_joints_;       // per grasp-view pair: the joints placing its links
  int n_max_ = 1;
  bool has_table_ = false;
  Pose X_PW_ = Pose::Identity();
};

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
  assert(n <= w.term.size());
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
  TrajectoryPoint squeeze{"squeeze", c.best_X, (c.best_q + p_.experts.squeeze_gamma * dq).cwiseMax(lo).cwiseMin(hi)};
  g.trajectory = {pre, grasp, squeeze};
  return g;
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
  std::map<std::string, int> per_demo;
  for (const Chain& c : chains) {
    if (c.pruned) {
      ++pruned;
      continue;
    }
    const std::string& demo = demonstration_of(c);
    if (static_cast<int>(out.size()) >= p_.candidates_out && per_demo[demo] >= p_.candidates_per_demonstration) continue;
    ++per_demo[demo];
    out.push_back(describe(c, workers_[0]));
    out.back().rank = static_cast<int>(out.size());
  }
  if (timing) timing->optimisation = seconds_since(t1), timing->cpu_optimisation = process_cpu_seconds() - c1;
  if (stats) {
    stats->table_pruned = pruned;
    for (const Worker& w : workers_)
      stats->proposals += w.proposals, stats->early_rejections += w.early_rejections, stats->link_terms += w.link_terms;
  }
  return out;
}

}  // namespace

std::vector<RankedGrasp> generate_and_optimise(const InferenceInputs& in, const PlanParams& params,
                                               PlanTiming* timing, PlanStats* stats, const PlanProgress& progress) {
  if (in.model->grasp_views.empty()) throw InputError("model", "has no grasp-view pair to plan with");
  Optimiser opt(in, params);
  return opt.run(timing, stats, progress);
}

RankedGrasp evaluate_grasp(const InferenceInputs& in, const PlanParams& params, int grasp_view,
                           const Pose& X_WH, const Eigen::VectorXd& q, bool* table_collision) {
  Optimiser opt(in, params);
  return opt.evaluate(grasp_view, X_WH, q, table_collision);
}

PlanResult plan_grasps(const GraspModel& model, const HandModel& hand, const PointCloud& view,
                       const PlanParams& params, const PlanProgress& progress) {
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  const auto t0 = Clock::now();
  if (!model.hand_hash.empty() && !hand.source_path().empty() && file_hash(hand.source_path()) != model.hand_hash)
    throw InputError(hand.source_path(), "is not the hand the model was trained with (" + model.hand_urdf +
                                             ", hash " + model.hand_hash + ")");
  if (static_cast<int>(model.dof_names.size()) != hand.num_dof() || model.dof_names != hand.dof_names())
    throw InputError(hand.source_path(), "has other actuated joints than the model's hand");
  PlanResult result;
  // 1. The test view: object points, features, object-view model (Eq. 8).
  ViewPrepParams prep = params.prep;
  prep.seed = params.seed;
  const PreparedView pv = prepare_view(view, prep);
  result.object = pv.object;
  result.table = pv.plane;
  result.warnings = pv.stats.warnings;
  FeatureParams fp = params.features;
  fp.descriptor = model.variant.descriptor;
  fp.threads = params.threads;
  SurfaceFeatures features = compute_features(pv.object, view.viewpoint(), fp);
  result.stats.view_points = view.size();
  result.stats.object_points = pv.object.size();
  result.stats.features = features.size();
  if (features.size() < 50)
    throw InputError(view.name(), "only " + std::to_string(features.size()) +
                                      " surface features on the object: too few points to plan a grasp");
  const SurfaceLookup lookup(features, params.distance, params.query.lookup);
  const ObjectViewModel test = build_object_view_model(std::move(features));
  result.timing.preparation = seconds_since(t0);
  say("view: " + std::to_string(view.size()) + " points, object " + std::to_string(pv.object.size()) + " points, " +
      std::to_string(result.stats.features) + " features (" + std::to_string(result.timing.preparation) + " s)");

  // 2. Query densities (Alg. 2).
  auto t1 = Clock::now();
  const double c1 = process_cpu_seconds();
  result.query_densities = build_query_densities(model, test, lookup, params);
  result.timing.query_densities = seconds_since(t1);
  result.timing.cpu_query_densities = process_cpu_seconds() - c1;
  result.stats.query_densities = result.query_densities.size();
  for (const auto& q : result.query_densities) result.stats.empty_query_densities += q.empty();
  say("query densities: " + std::to_string(result.query_densities.size()) + " (" +
      std::to_string(result.stats.empty_query_densities) + " empty) in " + std::to_string(result.timing.query_densities) + " s");
  if (result.stats.empty_query_densities == result.query_densities.size())
    throw InputError(view.name(), "no query density has kernels: the object's surface matches none of the model's contacts");

  // 3-5. Generation, annealing, selection.
  InferenceInputs in;
  in.model = &model;
  in.hand = &hand;
  in.query_densities = &result.query_densities;
  for (const auto& p : pv.object.points) in.object_points.push_back(p.cast<double>());
  if (params.experts.mirror_unseen && pv.plane) {
    const std::vector<Eigen::Vector3d> back =
        mirror_unseen_side(in.object_points, view.viewpoint(), pv.plane->coefficients.head<3>());
    in.object_points.insert(in.object_points.end(), back.begin(), back.end());
  }
  in.table = pv.plane;
  result.candidates = generate_and_optimise(in, params, &result.timing, &result.stats, progress);
  say("optimisation: " + std::to_string(params.annealing.steps) + " steps in " + std::to_string(result.timing.optimisation) +
      " s, " + std::to_string(result.candidates.size()) + " candidates (" + std::to_string(result.stats.table_pruned) +
      " pruned by the table)");
  result.timing.total = seconds_since(t0);
  return result;
}

}  // namespace gengrasp
