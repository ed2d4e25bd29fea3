#include "core/cloud/cloud_stats.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace gengrasp {

CloudStats compute_stats(const PointCloud& cloud) {
  CloudStats s;
  s.points = cloud.size();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& pf : cloud.points) {
    if (!is_finite_point(pf)) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    if (s.finite == 0) s.min = s.max = p;
    s.min = s.min.cwiseMin(p);
    s.max = s.max.cwiseMax(p);
    sum += p;
    ++s.finite;
  }
  if (s.finite) s.centroid = sum / static_cast<double>(s.finite);
  return s;
}

UnitsCheck check_units(const PointCloud& cloud, const UnitsCheckParams& params) {
  UnitsCheck check;
  // Up to ~100k evenly strided finite points are enough for percentiles.
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / 100000);
  std::vector<float> axis[3];
  for (std::size_t i = 0; i < cloud.size(); i += stride)
    if (is_finite_point(cloud.points[i]))
      for (int k = 0; k < 3; ++k) axis[k].push_back(cloud.points[i][k]);
  if (axis[0].empty()) return check;
  int worst = 0;
  for (int k = 0; k < 3; ++k) {
    std::vector<float>& v = axis[k];
    const std::size_t lo = v.size() * 2 / 100, hi = (v.size() * 98) / 100;
    std::nth_element(v.begin(), v.begin() + lo, v.end());
    const float a = v[lo];
    std::nth_element(v.begin(), v.begin() + std::min(hi, v.size() - 1), v.end());
    const float b = v[std::min(hi, v.size() - 1)];
    if (b - a > check.robust_extent) {
      check.robust_extent = b - a;
      worst = k;
    }
  }
  char text[256];
  if (check.robust_extent > params.error_extent) {
    check.verdict = UnitsVerdict::kNotMetres;
    std::snprintf(text, sizeof text,
                  "the cloud spans %.1f \"metres\" along %c, far more than a tabletop view: it "
                  "looks like millimetres; set the unit scale to 0.001 (--scale 0.001)",
                  check.robust_extent, "xyz"[worst]);
    check.message = text;
  } else if (check.robust_extent > params.warn_extent) {
    check.verdict = UnitsVerdict::kSuspicious;
    std::snprintf(text, sizeof text,
                  "the cloud spans %.1f m along %c, large for a tabletop view: check its units "
                  "(--scale)",
                  check.robust_extent, "xyz"[worst]);
    check.message = text;
  }
  return check;
}

double fraction_in_front_of_camera(const PointCloud& cloud) {
  const Eigen::Vector3d c = cloud.X_WC.translation();
  const Eigen::Vector3d axis = cloud.X_WC.linear().col(2);
  std::size_t finite = 0, front = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!is_finite_point(p)) continue;
    ++finite;
    front += (p.cast<double>() - c).dot(axis) > 0.0;
  }
  return finite ? static_cast<double>(front) / static_cast<double>(finite) : 0.0;
}

}  // namespace gengrasp
