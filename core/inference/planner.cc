// The planner's pipeline (Sec. 6, Alg. 2): the test view, its query densities, then the
// optimiser's stages (optimiser.h); and the experts' formulas of Eqs. 35-36.
#include "core/inference/planner.h"

#include <algorithm>
#include <cmath>

#include "core/cloud/view_description.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/density/object_view_model.h"
#include "core/inference/optimiser.h"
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

using planning::Clock;
using planning::Optimiser;
using planning::process_cpu_seconds;

std::vector<RankedGrasp> generate_and_optimise(const GraspModel& model, const HandModel& hand,
                                               const std::vector<QueryDensity>& query_densities,
                                               const SeenObject& seen, const PlanParams& params,
                                               PlanTiming* timing, PlanStats* stats, const PlanProgress& progress) {
  if (model.grasp_views.empty()) throw InputError("model", "has no grasp-view pair to plan with");
  Optimiser opt(model, hand, query_densities, seen, params);
  return opt.run(timing, stats, progress);
}

RankedGrasp evaluate_grasp(const GraspModel& model, const HandModel& hand,
                           const std::vector<QueryDensity>& query_densities, const SeenObject& seen,
                           const PlanParams& params, int grasp_view, const Pose& X_WH, const Eigen::VectorXd& q,
                           bool* table_collision) {
  Optimiser opt(model, hand, query_densities, seen, params);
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
  DescribedView described = describe_view(view, params.prep, params.features, model.variant.descriptor, params.seed, params.threads);
  const PreparedView& pv = described.prepared;
  result.object = pv.object;
  result.table = pv.plane;
  result.warnings = pv.stats.warnings;
  SurfaceFeatures& features = described.features;
  result.stats.view_points = view.size();
  result.stats.object_points = pv.object.size();
  result.stats.features = features.size();
  require_query_features(features, view);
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
  SeenObject seen;
  for (const auto& p : pv.object.points) seen.object_points.push_back(p.cast<double>());
  if (params.experts.mirror_unseen && pv.plane) {
    const std::vector<Eigen::Vector3d> back =
        mirror_unseen_side(seen.object_points, view.viewpoint(), pv.plane->coefficients.head<3>());
    seen.object_points.insert(seen.object_points.end(), back.begin(), back.end());
  }
  seen.table = pv.plane;
  result.candidates =
      generate_and_optimise(model, hand, result.query_densities, seen, params, &result.timing, &result.stats, progress);
  say("optimisation: " + std::to_string(params.annealing.steps) + " steps in " + std::to_string(result.timing.optimisation) +
      " s, " + std::to_string(result.candidates.size()) + " candidates (" + std::to_string(result.stats.table_pruned) +
      " pruned by the table)");
  result.timing.total = seconds_since(t0);
  return result;
}

}  // namespace gengrasp
