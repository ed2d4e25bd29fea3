#include "core/cloud/view_prep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/random.h"

namespace gengrasp {
namespace {

std::string box_text(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  char text[200];
  std::snprintf(text, sizeof text, "[%.3f, %.3f, %.3f] .. [%.3f, %.3f, %.3f]", a.x(), a.y(), a.z(),
                b.x(), b.y(), b.z());
  return text;
}

// The table the user gave, as a plane with a unit normal (no inliers yet).
PlaneFit given_table(const ViewPrepParams& params) {
  if (!(params.table->allFinite() && params.table->head<3>().norm() > 1e-9))
    throw std::invalid_argument("prepare_view: the given table has no normal");
  PlaneFit fit;
  fit.found = true;
  fit.coefficients = *params.table / params.table->head<3>().norm();
  return fit;
}

// Step 4: removes the plane with the most inliers, or the table given (and what lies beyond it).
PointCloud remove_support_plane(const PointCloud& cloud, const ViewPrepParams& params,
                                PreparedView& view) {
  PlaneFit fit;
  if (params.up && !(params.up->allFinite() && params.up->norm() > 1e-9))
    throw std::invalid_argument("prepare_view: the given up direction is zero");
  if (params.table) {
    fit = given_table(params);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (std::abs(fit.signed_distance(cloud.points[i].cast<double>())) <= params.plane.threshold)
        fit.inliers.push_back(static_cast<int>(i));
  } else {
    Rng rng(params.seed);
    fit = fit_plane_ransac(cloud.points, params.plane, rng);
    if (!fit.found || fit.inliers.size() < params.plane_min_inliers) {
      view.stats.warnings.push_back("no supporting plane of at least " +
                                    std::to_string(params.plane_min_inliers) +
                                    " points found; nothing removed");
      return cloud;
    }
  }
  // Orient the normal along up when it is known, else towards the camera.
  if (params.up) {
    const Eigen::Vector3d up = params.up->normalized();
    if (fit.coefficients.head<3>().dot(up) < 0) fit.coefficients = -fit.coefficients;
    const double tilt = std::acos(std::clamp(fit.coefficients.head<3>().dot(up), -1.0, 1.0)) * 180.0 / M_PI;
    if (fit.signed_distance(cloud.viewpoint()) < 0)
      view.stats.warnings.push_back("the camera is below the table by --up: is up the other way?");
    if (!params.table && tilt > params.max_up_angle_deg) {
      view.stats.warnings.push_back("the largest plane is tilted " + std::to_string(static_cast<int>(tilt)) +
                                    " degrees from --up: not the table; nothing removed");
      return cloud;
    }
  } else if (fit.signed_distance(cloud.viewpoint()) < 0) {
    fit.coefficients = -fit.coefficients;
  }
  view.stats.plane_inliers = fit.inliers.size();
  std::vector<int> keep;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double d = fit.signed_distance(cloud.points[i].cast<double>());
    const bool off_plane = params.keep_above_plane ? d > params.plane.threshold
                                                   : std::abs(d) > params.plane.threshold;
    if (off_plane) keep.push_back(static_cast<int>(i));
  }
  view.plane = std::move(fit);
  return select_points(cloud, keep);
}

// Step 5: the index of the chosen cluster.
int choose_cluster(const PointCloud& scene, const std::vector<std::vector<int>>& clusters,
                   const ViewPrepParams& params) {
  if (params.choice == ClusterChoice::kLargest) return 0;
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int i : clusters[c]) {
      const double d2 = (scene.points[i].cast<double>() - params.near_point).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(c);
    }
  return best;
}

}  // namespace

PreparedView prepare_view(const PointCloud& input, const ViewPrepParams& params) {
  const std::string name = input.name();
  PreparedView view;
  ViewPrepStats& st = view.stats;
  st.input_points = input.size();
  if (input.empty()) throw InputError(name, "the cloud has no points");
  PointCloud cloud = finite_points(input);
  st.finite_points = cloud.size();
  if (cloud.empty())
    throw InputError(name, "all " + std::to_string(input.size()) + " points are NaN or infinite");
  scale_cloud(cloud, params.unit_scale);
  const UnitsCheck units = check_units(cloud, params.units);
  if (units.verdict == UnitsVerdict::kNotMetres) throw InputError(name, units.message);
  if (units.verdict == UnitsVerdict::kSuspicious) st.warnings.push_back(units.message);

  if (params.workspace) {
    const CloudStats before = compute_stats(cloud);
    cloud = crop_box(cloud, *params.workspace);
    if (cloud.empty())
      throw InputError(name, "no point lies inside the workspace box " +
                                 box_text(params.workspace->min, params.workspace->max) +
                                 "; the cloud's bounds are " + box_text(before.min, before.max));
  }
  st.in_workspace = cloud.size();

  if (params.remove_plane) {
    cloud = remove_support_plane(cloud, params, view);
  } else if (params.table) {  // nothing removed, but the given table is still the table
    PlaneFit given = given_table(params);
    if (params.up && given.coefficients.head<3>().dot(*params.up) < 0) given.coefficients = -given.coefficients;
    view.plane = std::move(given);
  }
  st.above_plane = cloud.size();
  if (cloud.empty()) throw InputError(name, "no point is left after removing the supporting plane");
  view.scene = cloud;

  PointCloud object;
  if (params.cluster) {
    const auto clusters = euclidean_clusters(cloud, params.clusters);
    if (clusters.empty()) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "no cluster of at least %d points (tolerance %.3g m) among the %zu points "
                    "left after cropping and removing the plane",
                    params.clusters.min_size, params.clusters.tolerance, cloud.size());
      throw InputError(name, text);
    }
    for (const auto& c : clusters) view.clusters.push_back(select_points(cloud, c));
    view.object_cluster = choose_cluster(cloud, clusters, params);
    object = view.clusters[view.object_cluster];
  } else {
    object = cloud;
  }
  st.cluster_points = object.size();
  if (params.remove_outliers) object = remove_statistical_outliers(object, params.outliers);
  st.after_outliers = object.size();
  object = voxel_downsample(object, params.voxel_size);
  st.object_points = object.size();
  view.object = std::move(object);
  return view;
}

}  // namespace gengrasp
