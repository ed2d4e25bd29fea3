// INTERNAL to core/cloud and core/density .cc files: conversions to PCL types.
// Never include from a header; PCL headers compile slowly.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

#include "core/cloud/point_cloud.h"

namespace gengrasp::pcl_bridge {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  out->points.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    out->points[i] = pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z());
  out->width = static_cast<std::uint32_t>(points.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

}  // namespace gengrasp::pcl_bridge
