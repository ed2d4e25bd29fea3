// Grasp inference (Sec. 6, Kopicki 2019): from a grasp model and one view of a
// novel object to ranked grasps with reach-to-grasp trajectories.
//
//   1. prepare the view, features, the test object-view model (Eq. 8);
//   2. query densities, one per prototype (Alg. 2);
//   3. generation: H^1 initial grasps (Sec. 6.2);
//   4. simulated annealing on Eq. 34, selection at the selection steps by the
//      normalised likelihood of Eq. 36 with the soft collision expert (Eq. 35),
//      pruning paths that hit the table;
//   5. the ranked list.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/inference/plan_params.h"
#include "core/inference/query_density.h"
#include "core/inference/ranked_grasp.h"
#include "core/learning/grasp_model.h"

namespace gengrasp {

// Wall-clock seconds per stage, and the CPU seconds of the whole process
// (all threads) in the same stages: on a shared machine the second says what
// the work cost.
struct PlanTiming {
  double preparation = 0, query_densities = 0, generation = 0, optimisation = 0, total = 0;
  double selection = 0;  // the part of optimisation spent ranking (collision expert and table checks)
  double cpu_query_densities = 0, cpu_generation = 0, cpu_optimisation = 0;
};

struct PlanStats {
  std::size_t view_points = 0, object_points = 0, features = 0;
  std::size_t query_densities = 0, empty_query_densities = 0;
  std::size_t generated = 0;
  std::size_t table_pruned = 0;
  std::size_t proposals = 0;        // annealing proposals made
  std::size_t early_rejections = 0; // ... rejected before every link term was evaluated
  std::size_t link_terms = 0;       // query density evaluations the proposals needed
};

struct PlanResult {
  std::vector<RankedGrasp> candidates;
  PlanTiming timing;
  PlanStats stats;
  std::vector<QueryDensity> query_densities;  // kept for drawing
  PointCloud object;                          // the prepared test object's points
  std::optional<PlaneFit> table;              // the supporting plane, when found
  std::vector<std::string> warnings;          // from view preparation (no table found, ...)
};

using PlanProgress = std::function<void(const std::string&)>;

// Throws InputError when the model was made for another hand, or the view has
// too few points to work with.
PlanResult plan_grasps(const GraspModel& model, const HandModel& hand, const PointCloud& view,
                       const PlanParams& params, const PlanProgress& progress = {});

// What the test view gives the stages after the query densities: the object's points (the
// collision expert's) and the supporting plane (table pruning).
struct SeenObject {
  std::vector<Eigen::Vector3d> object_points;  // W
  std::optional<PlaneFit> table;
};

// The stage of plan_grasps after query densities, for tests and benchmarks:
// generation and optimisation of `model`'s grasps for `hand` against given query densities
// (one per prototype and link, Alg. 2) and the seen object.
// `progress` hears of the generation and of each annealing segment (at every selection step).
std::vector<RankedGrasp> generate_and_optimise(const GraspModel& model, const HandModel& hand,
                                               const std::vector<QueryDensity>& query_densities,
                                               const SeenObject& seen, const PlanParams& params,
                                               PlanTiming* timing = nullptr, PlanStats* stats = nullptr,
                                               const PlanProgress& progress = {});

// Scores one given grasp exactly as the final ranking does (experts, path,
// table), without optimising it. For tests and for re-checking a stored grasp.
RankedGrasp evaluate_grasp(const GraspModel& model, const HandModel& hand,
                           const std::vector<QueryDensity>& query_densities, const SeenObject& seen,
                           const PlanParams& params, int grasp_view, const Pose& X_WH, const Eigen::VectorXd& q,
                           bool* table_collision = nullptr);

// Eq. 36: log ||L|| = log L_W + log L_C + (N_max / N_gm) log L_Q.
double normalised_log_likelihood(double log_collision, double log_hand_config, double log_query,
                                 int n_max, int n_gm);

// Eq. 35's soft collision expert: log L_W = -weight (exp(depth / scale) - 1).
double log_collision_expert(double depth, const ExpertParams& params);

}  // namespace gengrasp
