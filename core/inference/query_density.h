// Query densities (Eqs. 27-33, Alg. 2, Kopicki 2019): for each contact-model
// prototype, a density over the pose of its hand link on the test object.
#pragma once

#include <vector>

#include "core/density/kernel_density.h"
#include "core/density/object_view_model.h"
#include "core/inference/plan_params.h"
#include "core/inference/query_index.h"
#include "core/inference/surface_lookup.h"
#include "core/learning/grasp_model.h"

namespace gengrasp {

struct QueryDensity {
  int prototype = -1;
  KernelDensity density{0};  // over link poses in the world (Eq. 33), weights normalised
  QueryDensityIndex index;   // the same density laid out for fast evaluation (annealing)
  int rejected = 0;          // draws whose descriptor matched no prototype kernel
  bool empty() const { return density.empty(); }
};

// Eq. 29's divergence d_dd(s <> M_l, O): the mean over `subset` of the
// prototype's surface kernels moved into the world by link pose X_WL of their
// distance to the test surface (Eq. 21), divided by the cap (0 = perfect fit, 1 = none).
double transformed_divergence(const SurfacePatch& patch, const std::vector<int>& subset,
                              const Pose& X_WL, const SurfaceLookup& test);

// Alg. 2 for every prototype of `model` against the test object-view model.
// Vanilla weighting (A1, A2): importance weight M_l(r) through the sampling of
// (v, r) jointly with the prototype's kernels; new evaluation (A3-A6):
// exp(-phi d_dd). Parallel over prototypes, each with its own random stream
// (Rng::stream(seed, l)), so results do not depend on the thread count.
std::vector<QueryDensity> build_query_densities(const GraspModel& model, const ObjectViewModel& test,
                                                const SurfaceLookup& lookup, const PlanParams& params);

}  // namespace gengrasp
