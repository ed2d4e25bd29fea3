// Preparing one view for modelling: from a raw capture to the object's points.
//
// Steps, in order, each configurable (ViewPrepParams):
//   1. drop NaN/infinite points;
//   2. multiply by the unit scale (0.001 for millimetres), then refuse clouds
//      whose extent is clearly not metres (check_units);
//   3. crop to the workspace box (optional; how a user says where the table is
//      in a real scene with far walls and floors);
//   4. remove the supporting plane: RANSAC plane with the most inliers
//      (plane_fit.h), or the table the user gave; its inliers go, and so
//      (keep_above_plane) does everything on the side of the plane away from
//      the camera (or below it, when up is given);
//   5. Euclidean clustering; keep the largest cluster or the one nearest to a
//      given point;
//   6. statistical outlier removal on the object's cluster;
//   7. voxel-grid downsampling of the object's cluster.
// All coordinates are in the cloud's frame W, metres after scaling.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud/cloud_filters.h"
#include "core/cloud/cloud_stats.h"
#include "core/cloud/plane_fit.h"
#include "core/cloud/point_cloud.h"

namespace gengrasp {

enum class ClusterChoice {
  kLargest,  // the cluster with the most points
  kNearest,  // the cluster with a point nearest to ViewPrepParams::near_point
};

struct ViewPrepParams {
  double unit_scale = 1.0;                  // file units to metres (0.001 for mm)
  UnitsCheckParams units;                   // what extent counts as "not metres"
  std::optional<WorkspaceBox> workspace;    // crop box in W (after scaling); none: no crop
  bool remove_plane = true;                 // step 4
  PlaneFitParams plane;                     // RANSAC threshold 1 cm, up to 1000 hypotheses
  // The table where the user knows it (plan --table): the plane a x + b y + c z + d = 0 in W,
  // taken instead of the fit (its inliers: the points within plane.threshold).
  std::optional<Eigen::Vector4d> table;
  // Which way is up in W (plan --up): the plane's normal is turned along it (else towards the
  // camera), and a fitted plane tilted more than max_up_angle_deg from it is not the table.
  std::optional<Eigen::Vector3d> up;
  double max_up_angle_deg = 30.0;
  std::size_t plane_min_inliers = 1000;     // a smaller best plane is not a table: keep all
  bool keep_above_plane = true;             // also drop points beyond the plane from the camera (below it, with up)
  bool cluster = true;                      // step 5; false keeps everything left
  ClusterParams clusters;                   // tolerance 1 cm, min 100 points
  ClusterChoice choice = ClusterChoice::kLargest;
  Eigen::Vector3d near_point = Eigen::Vector3d::Zero();  // for kNearest, in W
  bool remove_outliers = true;              // step 6
  OutlierParams outliers;                   // 20 neighbours, 2 standard deviations
  double voxel_size = 0.005;                // m; step 7; <= 0 keeps full resolution
  std::uint64_t seed = 1;                   // RANSAC's random generator
};

struct ViewPrepStats {
  std::size_t input_points = 0;   // including NaNs
  std::size_t finite_points = 0;
  std::size_t in_workspace = 0;   // after the crop (== finite without a box)
  std::size_t plane_inliers = 0;
  std::size_t above_plane = 0;    // left for clustering
  std::size_t cluster_points = 0; // the chosen cluster
  std::size_t after_outliers = 0;
  std::size_t object_points = 0;  // after downsampling
  std::vector<std::string> warnings;
};

struct PreparedView {
  PointCloud object;                  // the object's points, prepared (steps 1-7)
  std::vector<PointCloud> clusters;   // every cluster found (step 5), largest first
  int object_cluster = -1;            // index of the chosen one in clusters (-1: no clustering)
  PointCloud scene;                   // the points left after step 4 (scaled, cropped)
  std::optional<PlaneFit> plane;      // the removed plane, normal towards the camera (or along params.up)
  ViewPrepStats stats;
};

// Runs steps 1-7. Throws InputError naming the cloud when there is nothing
// to work with: an empty cloud, all points NaN, units that are clearly not
// metres, no point in the workspace, nothing left above the plane, or no
// cluster of the minimum size.
PreparedView prepare_view(const PointCloud& cloud, const ViewPrepParams& params = {});

}  // namespace gengrasp
