// INTERNAL to core/inference: the planner's optimiser (Sec. 6, Alg. 2, Kopicki 2019), shared by
// its stages, each in its own file:
//   optimiser.cc        generation (Sec. 6.2) and simulated annealing (Eq. 34), the driver (run)
//   path_expert.cc      the collision expert over the reach-to-grasp motion (Eq. 35), the table
//   grasp_selection.cc  selection by Eq. 36 and the description of a ranked grasp
//   planner.cc          the pipeline: the view, query densities, then this
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/parallel.h"
#include "core/common/random.h"
#include "core/common/stopwatch.h"
#include "core/hand/collision.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"
#include "core/inference/planner.h"

namespace gengrasp::planning {

using Clock = SteadyClock;

// CPU seconds used by this process so far (all its threads).
double process_cpu_seconds();

inline int thread_count(int requested, std::size_t work) { return parallel::worker_count(requested, work); }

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
std::vector<std::size_t> order_by(const std::vector<int>& key);

// Chain indices ordered by grasp-view pair (then index): chains of one pair
// read the same query densities, so running them together keeps those in
// cache. Only the order of independent work changes, never a result.
std::vector<std::size_t> by_grasp_view(const std::vector<Chain>& chains);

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
  Optimiser(const GraspModel& model, const HandModel& hand, const std::vector<QueryDensity>& query_densities,
            const SeenObject& seen, const PlanParams& p)
      : p_(p), model_(model), hand_(hand), qds_(query_densities),
        penetration_(hand_, seen.object_points), collision_(hand_) {
    for (const auto& gv : model_.grasp_views) n_max_ = std::max(n_max_, static_cast<int>(gv.links.size()));
    for (const auto& h : model_.hand_configs) approach_delta_.push_back(h.approach() - h.grasp());
    for (const auto& gv : model_.grasp_views) gv_joints_.push_back(joints_placing(hand_, gv.links));
    if (seen.table) {
      // Frame P with the table plane as z = 0 and +z on the side the view keeps (towards the camera, or along --up).
      const Eigen::Vector3d n = seen.table->coefficients.head<3>();
      const Eigen::Vector3d o = -seen.table->coefficients[3] * n;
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
  // Whether a chain's grasp-view pair is a reserve one (PlanParams::reserve_max_contacts).
  bool is_reserve(const Chain& c) const {
    return p_.reserve_max_contacts > 0 &&
           static_cast<int>(model_.grasp_views[static_cast<std::size_t>(c.gv)].links.size()) <= p_.reserve_max_contacts;
  }
  const Eigen::VectorXd& approach_delta(int grasp) const { return approach_delta_[static_cast<std::size_t>(grasp)]; }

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

}  // namespace gengrasp::planning
