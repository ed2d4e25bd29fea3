#include "core/cloud/cloud_filters.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/cloud/pcl_bridge.h"
#include "core/common/error.h"

namespace gengrasp {

WorkspaceBox parse_workspace(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(d))
      throw InputError(what, "'" + item + "' is not a finite number");
    v.push_back(d);
  }
  if (v.size() != 6) throw InputError(what, "expected X0,Y0,Z0,X1,Y1,Z1 (6 numbers, metres)");
  WorkspaceBox box;
  for (int k = 0; k < 3; ++k) {
    box.min[k] = std::min(v[k], v[k + 3]);
    box.max[k] = std::max(v[k], v[k + 3]);
  }
  return box;
}

PointCloud crop_box(const PointCloud& cloud, const WorkspaceBox& box) {
  std::vector<int> keep;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_finite_point(cloud.points[i]) && box.contains(cloud.points[i]))
      keep.push_back(static_cast<int>(i));
  return select_points(cloud, keep);
}

PointCloud voxel_downsample(const PointCloud& cloud, double leaf) {
  std::vector<int> finite;
  PointCloud in = finite_points(cloud, &finite);
  if (!(leaf > 0)) return in;
  using Key = std::array<std::int64_t, 3>;
  std::vector<std::pair<Key, int>> keyed(in.size());
  const double inv = 1.0 / leaf;
  for (std::size_t i = 0; i < in.size(); ++i) {
    Key k;
    for (int a = 0; a < 3; ++a)
      k[a] = static_cast<std::int64_t>(std::clamp(std::floor(in.points[i][a] * inv), -4e18, 4e18));
    keyed[i] = {k, static_cast<int>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  PointCloud out;
  out.X_WC = cloud.X_WC;
  out.source = cloud.source;
  const bool normals = in.has_normals();
  for (std::size_t b = 0; b < keyed.size();) {
    std::size_t e = b;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), nsum = Eigen::Vector3d::Zero();
    while (e < keyed.size() && keyed[e].first == keyed[b].first) {
      sum += in.points[keyed[e].second].cast<double>();
      if (normals && is_finite_point(in.normals[keyed[e].second]))
        nsum += in.normals[keyed[e].second].cast<double>();
      ++e;
    }
    out.points.push_back((sum / static_cast<double>(e - b)).cast<float>());
    if (normals) {
      const double len = nsum.norm();
      out.normals.push_back(len > 0 ? Eigen::Vector3f((nsum / len).cast<float>())
                                    : Eigen::Vector3f::Constant(std::nanf("")));
    }
    b = e;
  }
  make_unorganised(out);
  return out;
}

PointCloud remove_statistical_outliers(const PointCloud& cloud, const OutlierParams& params) {
  PointCloud in = finite_points(cloud);
  if (params.neighbours <= 0 || in.size() <= static_cast<std::size_t>(params.neighbours)) return in;
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(pcl_bridge::to_pcl(in.points));
  sor.setMeanK(params.neighbours);
  sor.setStddevMulThresh(params.stddev);
  pcl::Indices kept;
  sor.filter(kept);
  std::sort(kept.begin(), kept.end());
  return select_points(in, std::vector<int>(kept.begin(), kept.end()));
}

std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud,
                                                 const ClusterParams& params) {
  std::vector<int> finite;
  const PointCloud in = finite_points(cloud, &finite);
  std::vector<std::vector<int>> clusters;
  if (in.empty()) return clusters;
  const auto pcl_cloud = pcl_bridge::to_pcl(in.points);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(pcl_cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(params.tolerance);
  ec.setMinClusterSize(std::max(1, params.min_size));
  ec.setMaxClusterSize(params.max_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(pcl_cloud);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  for (const pcl::PointIndices& c : found) {
    std::vector<int> idx;
    idx.reserve(c.indices.size());
    for (int i : c.indices) idx.push_back(finite[i]);
    std::sort(idx.begin(), idx.end());
    clusters.push_back(std::move(idx));
  }
  // Largest first; ties by first index, so the order is deterministic.
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace gengrasp
