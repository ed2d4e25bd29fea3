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

std::optional<Eigen::Vector3d> unseen_axis(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& p_WCamera,
                                           const Eigen::Vector3d& up, double top_band) {
  if (p_W.size() < 10) return std::nullopt;
  const Eigen::Vector3d u = up.normalized();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : p_W) c += p;
  c /= static_cast<double>(p_W.size());
  Eigen::Vector3d d = c - p_WCamera;
  d -= d.dot(u) * u;  // horizontal viewing direction
  if (d.norm() < 1e-6) return std::nullopt;
  d.normalize();
  const Eigen::Vector3d across = u.cross(d);
  double s_front = INFINITY, t_lo = INFINITY, t_hi = -INFINITY, top = -INFINITY;
  for (const Eigen::Vector3d& p : p_W) {
    const Eigen::Vector3d v = p - c;
    s_front = std::min(s_front, v.dot(d));
    t_lo = std::min(t_lo, v.dot(across)), t_hi = std::max(t_hi, v.dot(across));
    top = std::max(top, v.dot(u));
  }
  double s_top_lo = INFINITY, s_top_hi = -INFINITY;
  for (const Eigen::Vector3d& p : p_W) {
    const Eigen::Vector3d v = p - c;
    if (v.dot(u) < top - top_band) continue;
    s_top_lo = std::min(s_top_lo, v.dot(d)), s_top_hi = std::max(s_top_hi, v.dot(d));
  }
  const double s_top = 0.5 * (s_top_lo + s_top_hi);
  const bool top_seen = s_top_hi - s_top_lo > 0.01 || s_top - s_front > 0.01;
  const double s_axis = top_seen ? s_top : s_front + 0.5 * (t_hi - t_lo);
  return Eigen::Vector3d(c + s_axis * d + 0.5 * (t_lo + t_hi) * across);
}

std::vector<Eigen::Vector3d> turned_about_axis(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& up) {
  const Eigen::Vector3d u = up.normalized();
  std::vector<Eigen::Vector3d> out;
  out.reserve(p_W.size());
  for (const Eigen::Vector3d& p : p_W) {
    Eigen::Vector3d h = a - p;
    h -= h.dot(u) * u;
    out.push_back(p + 2.0 * h);
  }
  return out;
}

}  // namespace gengrasp
