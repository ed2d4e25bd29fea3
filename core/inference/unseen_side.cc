#include "core/inference/unseen_side.h"

#include <algorithm>
#include <cmath>

namespace gengrasp {

std::vector<Eigen::Vector3d> mirror_unseen_side(const std::vector<Eigen::Vector3d>& p_WO,
                                                const Eigen::Vector3d& p_WCamera, const Eigen::Vector3d& up) {
  std::vector<Eigen::Vector3d> out;
  if (p_WO.size() < 10) return out;
  const Eigen::Vector3d u = up.normalized();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : p_WO) c += p;
  c /= static_cast<double>(p_WO.size());
  Eigen::Vector3d d = c - p_WCamera;
  d -= d.dot(u) * u;  // horizontal viewing direction
  if (d.norm() < 1e-6) return out;
  d.normalize();
  const Eigen::Vector3d across = u.cross(d);
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector3d& p : p_WO) {
    const double s = (p - c).dot(across);
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  const double R = 0.5 * (hi - lo);
  const Eigen::Vector3d a = c + d * (2.0 / M_PI) * R;
  out.reserve(p_WO.size());
  for (const Eigen::Vector3d& p : p_WO) {
    Eigen::Vector3d h = a - p;
    h -= h.dot(u) * u;
    out.push_back(p + 2.0 * h);
  }
  return out;
}

}  // namespace gengrasp
