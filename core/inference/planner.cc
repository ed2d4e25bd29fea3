#include "core/inference/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <thread>

#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/density/object_view_model.h"
#include "core/hand/collision.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"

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

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int thread_count(int requested, std::size_t work) {
  int t = requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min<int>(t, static_cast<int>(std::max<std::size_t>(work, 1))));
}

// Contiguous static chunks: which thread does which item never changes a result,
// because every item carries its own random stream.
template <class Worker, class F>
void parallel_for(std::size_t n, std::vector<Worker>& workers, F&& f) {
  const std::size_t T = workers.size();
  auto run = [&](std::size_t t) {
    const std::size_t b = n * t / T, e = n * (t + 1) / T;
    for (std::size_t i = b; i < e; ++i) f(i, workers[t]);
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < T; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& th : pool) th.join();
}

struct Chain {
  int gv = -1, seed_link = -1;
  Pose X = Pose::Identity(), best_X = Pose::Identity();
  Eigen::VectorXd q, best_q;
  double objective = -INFINITY, best_objective = -INFINITY;
  double score = -INFINITY;  // Eq. 36 at the last selection
  double depth = 0.0, log_collision = 0.0;
  bool pruned = false;
  Rng rng;
};

struct Worker {
  HandWorkspace ws, ws_table;
  PenetrationResult pen;
  Eigen::VectorXd q_prop, q_path;
};

class Optimiser {
 public:
  Optimiser(const InferenceInputs& in, const PlanParams& p)
      : in_(in), p_(p), model_(*in.model), hand_(*in.hand), qds_(*in.query_densities),
        penetration_(hand_, in.object_points), collision_(hand_) {
    for (const auto& gv : model_.grasp_views) n_max_ = std::max(n_max_, static_cast<int>(gv.links.size()));
    if (in.table) {
      // Frame P with the table plane as z = 0 and +z towards the camera side.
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
      w.ws_table = make_workspace(hand_);
      w.pen = penetration_.make_result();
      w.q_prop = Eigen::VectorXd::Zero(hand_.num_dof());
      w.q_path = Eigen::VectorXd::Zero(hand_.num_dof());
    }
  }

  std::vector<RankedGrasp> run(PlanTiming* timing, PlanStats* stats);
  RankedGrasp evaluate(int grasp_view, const Pose& X_WH, const Eigen::VectorXd& q, bool* table) {
    Chain c;
    c.gv = grasp_view;
    c.X = c.best_X = X_WH;
    c.q = c.best_q = q;
    c.objective = c.best_objective = objective(c, X_WH, q, workers_[0]);
    evaluate_path(c, workers_[0]);
    if (table) *table = c.pruned;
    return describe(c, workers_[0]);
  }

 private:
  double objective(const Chain& c, const Pose& X, const Eigen::VectorXd& q, Worker& w) const;
  void generate(std::size_t j, Chain& c, Worker& w) const;
  void anneal_step(Chain& c, int step, Worker& w) const;
  void evaluate_path(Chain& c, Worker& w) const;
  void select(std::vector<Chain>& chains, std::size_t keep);
  RankedGrasp describe(const Chain& c, Worker& w) const;
  Eigen::VectorXd approach_delta(int grasp) const {
    const HandConfigModel& h = model_.hand_configs[static_cast<std::size_t>(grasp)];
    return h.approach() - h.grasp();
  }

  const InferenceInputs& in_;
  const PlanParams& p_;
  const GraspModel& model_;
  const HandModel& hand_;
  const std::vector<QueryDensity>& qds_;
  PenetrationQuery penetration_;
  HandCollision collision_;
  std::vector<Worker> workers_;
  int n_max_ = 1;
  bool has_table_ = false;
  Pose X_PW_ = Pose::Identity();
};

// Eq. 34 (log): log C^g(h_c) + sum_i log Q_l(i)(kin_i(h_w, h_c)).
double Optimiser::objective(const Chain& c, const Pose& X, const Eigen::VectorXd& q, Worker& w) const {
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  forward_kinematics(hand_, X, q, w.ws);
  double sum = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(q);
  for (std::size_t k = 0; k < gv.links.size(); ++k) {
    const QueryDensity& qd = qds_[static_cast<std::size_t>(gv.prototypes[k])];
    const Pose& X_WL = w.ws.X_WL[static_cast<std::size_t>(gv.links[k])];
    double lq = p_.experts.log_query_floor;
    if (!qd.empty()) lq = std::max(lq, qd.density.log_pdf_pose(X_WL.translation(), Eigen::Quaterniond(X_WL.rotation())));
    sum += lq;
  }
  return sum;
}

// Sec. 6.2: a grasp-view pair, one of its links, a link pose from that link's
// query density, a hand configuration from C^g, the wrist by kinematics.
void Optimiser::generate(std::size_t j, Chain& c, Worker& w) const {
  c.rng = Rng::stream(p_.seed ^ 0x6E6572617465ULL, j);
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
    c.objective = objective(c, c.X, c.q, w);
    c.best_X = c.X, c.best_q = c.q, c.best_objective = c.objective;
    return;
  }
  c.gv = 0, c.q = Eigen::VectorXd::Zero(hand_.num_dof()), c.best_q = c.q, c.pruned = true;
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
  const double L = objective(c, X, w.q_prop, w);
  const double delta = L - c.objective;
  if (delta >= 0 || c.rng.uniform() < std::exp(delta / (a.temperature * s))) {
    c.X = X;
    c.q = w.q_prop;
    c.objective = L;
    if (L > c.best_objective) c.best_X = X, c.best_q = c.q, c.best_objective = L;
  }
}

// The collision expert over the reach-to-grasp path of the chain's best state,
// and the table check; sets depth, log_collision, pruned and score.
void Optimiser::evaluate_path(Chain& c, Worker& w) const {
  if (c.pruned) return;
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  const Pose X_pre = c.best_X * model_.approach_offsets[static_cast<std::size_t>(gv.grasp)];
  const Eigen::VectorXd dq = approach_delta(gv.grasp);
  const int S = std::max(2, p_.experts.path_samples);
  const Eigen::Quaterniond q0(X_pre.rotation()), q1(c.best_X.rotation());
  double depth = 0.0;
  bool table = false;
  for (int t = 0; t < S; ++t) {
    const double alpha = static_cast<double>(t) / (S - 1);  // 0: pre-grasp, 1: grasp
    Pose X = Pose::Identity();
    X.linear() = q0.slerp(alpha, q1).toRotationMatrix();
    X.translation() = (1 - alpha) * X_pre.translation() + alpha * c.best_X.translation();
    for (Eigen::Index i = 0; i < c.best_q.size(); ++i)
      w.q_path[i] = std::clamp(c.best_q[i] + (1 - alpha) * dq[i], hand_.lower_limits()[i], hand_.upper_limits()[i]);
    forward_kinematics(hand_, X, w.q_path, w.ws);
    penetration_.evaluate(w.ws, w.pen);
    depth = std::max(depth, w.pen.max_depth);
    if (has_table_ && !table) {
      forward_kinematics(hand_, X_PW_ * X, w.q_path, w.ws_table);
      table = collision_.table_collision(w.ws_table, p_.experts.table_clearance);
    }
  }
  c.depth = depth;
  c.log_collision = log_collision_expert(depth, p_.experts);
  c.pruned = table;
  const double log_c = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(c.best_q);
  c.score = normalised_log_likelihood(c.log_collision, log_c, c.best_objective - log_c, n_max_,
                                      static_cast<int>(gv.links.size()));
}

void Optimiser::select(std::vector<Chain>& chains, std::size_t keep) {
  parallel_for(chains.size(), workers_, [&](std::size_t i, Worker& w) { evaluate_path(chains[i], w); });
  std::vector<std::size_t> order(chains.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (chains[a].pruned != chains[b].pruned) return !chains[a].pruned;
    return chains[a].score > chains[b].score;
  });
  std::vector<Chain> kept;
  kept.reserve(std::min(keep, chains.size()));
  for (std::size_t k = 0; k < order.size() && kept.size() < keep; ++k) kept.push_back(std::move(chains[order[k]]));
  chains = std::move(kept);
}

RankedGrasp Optimiser::describe(const Chain& c, Worker& w) const {
  RankedGrasp g;
  const GraspView& gv = model_.grasp_views[static_cast<std::size_t>(c.gv)];
  g.grasp_view = c.gv;
  g.seed_link = c.seed_link;
  g.X_WH = c.best_X;
  g.q = c.best_q;
  g.log_hand_config = model_.hand_configs[static_cast<std::size_t>(gv.grasp)].log_density(c.best_q);
  forward_kinematics(hand_, c.best_X, c.best_q, w.ws);
  for (std::size_t k = 0; k < gv.links.size(); ++k) {
    const QueryDensity& qd = qds_[static_cast<std::size_t>(gv.prototypes[k])];
    const Pose& X_WL = w.ws.X_WL[static_cast<std::size_t>(gv.links[k])];
    double lq = p_.experts.log_query_floor;
    if (!qd.empty()) lq = std::max(lq, qd.density.log_pdf_pose(X_WL.translation(), Eigen::Quaterniond(X_WL.rotation())));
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
  const Eigen::VectorXd dq = approach_delta(gv.grasp);
  const Eigen::VectorXd& lo = hand_.lower_limits();
  const Eigen::VectorXd& hi = hand_.upper_limits();
  TrajectoryPoint pre{"pregrasp", c.best_X * model_.approach_offsets[static_cast<std::size_t>(gv.grasp)],
                      (c.best_q + dq).cwiseMax(lo).cwiseMin(hi)};
  TrajectoryPoint grasp{"grasp", c.best_X, c.best_q};
  TrajectoryPoint squeeze{"squeeze", c.best_X, (c.best_q + p_.experts.squeeze_gamma * dq).cwiseMax(lo).cwiseMin(hi)};
  g.trajectory = {pre, grasp, squeeze};
  return g;
}

std::vector<RankedGrasp> Optimiser::run(PlanTiming* timing, PlanStats* stats) {
  auto t0 = Clock::now();
  std::vector<Chain> chains(static_cast<std::size_t>(std::max(1, p_.initial_grasps)));
  parallel_for(chains.size(), workers_, [&](std::size_t j, Worker& w) { generate(j, chains[j], w); });
  if (timing) timing->generation = seconds_since(t0);
  if (stats) stats->generated = chains.size();

  auto t1 = Clock::now();
  const AnnealingParams& a = p_.annealing;
  for (int step = 1; step <= a.steps; ++step) {
    parallel_for(chains.size(), workers_, [&](std::size_t j, Worker& w) { anneal_step(chains[j], step, w); });
    if (std::find(a.selection_steps.begin(), a.selection_steps.end(), step) != a.selection_steps.end()) {
      const std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(chains.size() * a.keep_fraction)));
      select(chains, keep);
    }
  }
  select(chains, chains.size());
  std::vector<RankedGrasp> out;
  std::size_t pruned = 0;
  for (const Chain& c : chains) {
    if (c.pruned) {
      ++pruned;
      continue;
    }
    if (static_cast<int>(out.size()) >= p_.candidates_out) continue;
    out.push_back(describe(c, workers_[0]));
    out.back().rank = static_cast<int>(out.size());
  }
  if (timing) timing->optimisation = seconds_since(t1);
  if (stats) stats->table_pruned = pruned;
  return out;
}

}  // namespace

std::vector<RankedGrasp> generate_and_optimise(const InferenceInputs& in, const PlanParams& params,
                                               PlanTiming* timing, PlanStats* stats) {
  if (in.model->grasp_views.empty()) throw InputError("model", "has no grasp-view pair to plan with");
  Optimiser opt(in, params);
  return opt.run(timing, stats);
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
  result.query_densities = build_query_densities(model, test, lookup, params);
  result.timing.query_densities = seconds_since(t1);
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
  in.table = pv.plane;
  result.candidates = generate_and_optimise(in, params, &result.timing, &result.stats);
  say("generation: " + std::to_string(result.stats.generated) + " grasps in " + std::to_string(result.timing.generation) + " s");
  say("optimisation: " + std::to_string(params.annealing.steps) + " steps in " + std::to_string(result.timing.optimisation) +
      " s, " + std::to_string(result.candidates.size()) + " candidates (" + std::to_string(result.stats.table_pruned) +
      " pruned by the table)");
  result.timing.total = seconds_since(t0);
  return result;
}

}  // namespace gengrasp
