#include "core/cloud/point_cloud.h"

#include <cmath>

#include "core/common/error.h"

namespace gengrasp {

void make_unorganised(PointCloud& cloud) {
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
}

PointCloud select_points(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  out.X_WC = cloud.X_WC;
  out.source = cloud.source;
  out.points.reserve(indices.size());
  const bool normals = cloud.has_normals();
  if (normals) out.normals.reserve(indices.size());
  for (int i : indices) {
    out.points.push_back(cloud.points[static_cast<std::size_t>(i)]);
    if (normals) out.normals.push_back(cloud.normals[static_cast<std::size_t>(i)]);
  }
  make_unorganised(out);
  return out;
}

PointCloud finite_points(const PointCloud& cloud, std::vector<int>* kept) {
  std::vector<int> indices;
  indices.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_finite_point(cloud.points[i])) indices.push_back(static_cast<int>(i));
  PointCloud out = select_points(cloud, indices);
  if (kept) *kept = std::move(indices);
  return out;
}

PointCloud transformed(const PointCloud& cloud, const Pose& X_AW) {
  PointCloud out = cloud;
  const Eigen::Matrix3f R = X_AW.linear().cast<float>();
  const Eigen::Vector3f t = X_AW.translation().cast<float>();
  for (auto& p : out.points) p = R * p + t;  // NaN stays NaN
  for (auto& n : out.normals) n = R * n;
  out.X_WC = X_AW * cloud.X_WC;
  return out;
}

void scale_cloud(PointCloud& cloud, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InputError(cloud.name(), "unit scale must be positive and finite, got " +
                                       std::to_string(scale));
  if (scale == 1.0) return;
  const float s = static_cast<float>(scale);
  for (auto& p : cloud.points) p *= s;
  cloud.X_WC.translation() *= scale;
}

}  // namespace gengrasp
