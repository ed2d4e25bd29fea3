// FPFH descriptors through PCL (Rusu, Blodow & Beetz 2009), paper Sec. 4.2.
#include <pcl/features/fpfh_omp.h>
#include <pcl/search/kdtree.h>

#include <cmath>

#include "core/cloud/features.h"
#include "core/cloud/pcl_bridge.h"

namespace gengrasp {

std::vector<FpfhHistogram> compute_fpfh(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<Eigen::Vector3f>& normals,
                                        double radius, int threads) {
  std::vector<FpfhHistogram> out(points.size());
  if (points.empty()) return out;
  const auto cloud = pcl_bridge::to_pcl(points);
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals(new pcl::PointCloud<pcl::Normal>);
  pcl_normals->points.resize(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i)
    pcl_normals->points[i] = pcl::Normal(normals[i].x(), normals[i].y(), normals[i].z());
  pcl_normals->width = static_cast<std::uint32_t>(normals.size());
  pcl_normals->height = 1;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
  fpfh.setNumberOfThreads(threads > 0 ? static_cast<unsigned>(threads) : 0u);
  fpfh.setInputCloud(cloud);
  fpfh.setInputNormals(pcl_normals);
  fpfh.setSearchMethod(tree);
  fpfh.setRadiusSearch(radius);
  pcl::PointCloud<pcl::FPFHSignature33> result;
  fpfh.compute(result);
  for (std::size_t i = 0; i < out.size() && i < result.size(); ++i)
    for (int k = 0; k < 33; ++k) {
      const float v = result.points[i].histogram[k];
      out[i][k] = std::isfinite(v) ? v : 0.0f;
    }
  return out;
}

}  // namespace gengrasp
