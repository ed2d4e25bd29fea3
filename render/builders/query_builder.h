// A query density (Alg. 2) over a test view: its kernels (link poses) as
// small arrows coloured by weight, pointing from the link's origin towards the
// surface its prototype touches, over the test cloud.
#pragma once

#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/hand/hand_model.h"
#include "core/inference/plan_params.h"
#include "core/inference/query_density.h"
#include "core/learning/grasp_model.h"
#include "render/builders/picture.h"

namespace gengrasp::render {

// Small planning parameters for pictures: 2000 kernels per query density.
PlanParams query_picture_params();

// The query densities of every prototype for `view`, built by the pieces of
// plan_grasps (prepare_view, compute_features, SurfaceLookup,
// build_object_view_model, build_query_densities). Throws InputError when the
// view has fewer than 50 features on the object.
std::vector<QueryDensity> compute_query_densities(const GraspModel& model, const PointCloud& view,
                                                  const PlanParams& params);

// The prototype serving model link `link` in grasp view `grasp_view`; with
// grasp_view < 0 the first grasp view with that link whose density (in
// `densities`, may be empty) has kernels. Throws InputError naming --grasp-view
// or --link when there is none.
int query_prototype(const GraspModel& model, int link, int grasp_view,
                    const std::vector<QueryDensity>& densities);

struct QueryStyle {
  double arrow_length = 0.012;     // m
  double shaft_radius = 0.0007;    // m; colours follow the weight's rank (lightest dark, heaviest yellow)
  float link_opacity = 0.35f;      // the link drawn at the heaviest kernel
};

// The test cloud (grey), the kernels of `density` (prototype `prototype`, for
// hand link `hand_link` of `hand`) as arrows, and the link at the heaviest
// kernel. Nodes: "cloud", "kernels", "best_link".
Picture make_query_picture(const GraspModel& model, const HandModel& hand, int hand_link,
                           const PointCloud& view, const QueryDensity& density, int grasp_view,
                           const QueryStyle& style = {});

}  // namespace gengrasp::render
