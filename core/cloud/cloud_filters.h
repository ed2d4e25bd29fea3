// Point cloud filters used to prepare a view: crop, voxel grid, statistical
// outlier removal and Euclidean clustering. All take and return unorganised
// clouds of finite points (NaNs are dropped), keeping X_WC and source.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"

namespace gengrasp {

// An axis-aligned box in the cloud's frame, metres.
struct WorkspaceBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3f& p) const {
    return p.x() >= min.x() && p.y() >= min.y() && p.z() >= min.z() && p.x() <= max.x() &&
           p.y() <= max.y() && p.z() <= max.z();
  }
};

// "X0,Y0,Z0,X1,Y1,Z1" (corners in any order). Throws InputError naming `what`.
WorkspaceBox parse_workspace(const std::string& text, const std::string& what);

// The points inside the box.
PointCloud crop_box(const PointCloud& cloud, const WorkspaceBox& box);

// One point per occupied voxel of edge `leaf` (metres): the centroid of its
// points (normals averaged and renormalised when present). Voxels are ordered
// by their integer coordinates, so the result does not depend on input order
// within a voxel. leaf <= 0 returns the finite points unchanged.
PointCloud voxel_downsample(const PointCloud& cloud, double leaf);

struct OutlierParams {
  int neighbours = 20;    // k nearest neighbours whose mean distance is scored
  double stddev = 2.0;    // a point is an outlier above mean + stddev * sigma of the scores
};

// Statistical outlier removal (PCL's rule, on this project's grid): drops points whose mean distance to their
// k nearest neighbours is unusually large. Clouds with <= k points are returned as is.
PointCloud remove_statistical_outliers(const PointCloud& cloud, const OutlierParams& params);

struct ClusterParams {
  double tolerance = 0.01;       // m: points closer than this join one cluster
  int min_size = 100;            // smaller clusters are dropped
  int max_size = 10000000;       // larger clusters are dropped
};

// Euclidean clusters (PCL's definition, on this project's grid), as index lists into `cloud`, largest first.
std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud,
                                                 const ClusterParams& params);

}  // namespace gengrasp
