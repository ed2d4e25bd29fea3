#include "core/inference/unseen_side.h"

#include <algorithm>
#include <cmath>

namespace gengrasp {

namespace {

// The points' centroid and the horizontal viewing direction towards it (unit, with the
// direction across it), or false for fewer than 10 points or a camera straight above.
struct ViewFrame {
  Eigen::Vector3d u, c, d, across;
};
bool view_frame(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& p_WCamera, const Eigen::Vector3d& up,
                ViewFrame* f) {
  if (p_W.size() < 10) return false;
  f->u = up.normalized();
  f->c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : p_W) f->c += p;
  f->c /= static_cast<double>(p_W.size());
  f->d = f->c - p_WCamera;
  f->d -= f->d.dot(f->u) * f->u;  // horizontal viewing direction
  if (f->d.norm() < 1e-6) return false;
  f->d.normalize();
  f->across = f->u.cross(f->d);
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> mirror_unseen_side(const std::vector<Eigen::Vector3d>& p_WO,
                                                const Eigen::Vector3d& p_WCamera, const Eigen::Vector3d& up) {
  ViewFrame f;
  if (!view_frame(p_WO, p_WCamera, up, &f)) return {};
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector3d& p : p_WO) {
    const double s = (p - f.c).dot(f.across);
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  const double R = 0.5 * (hi - lo);
  return turned_about_axis(p_WO, f.c + f.d * (2.0 / M_PI) * R, up);
}

std::optional<Eigen::Vector3d> unseen_axis(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector3d& p_WCamera,
                                           const Eigen::Vector3d& up, double top_band) {
  ViewFrame f;
  if (!view_frame(p_W, p_WCamera, up, &f)) return std::nullopt;
  const Eigen::Vector3d &u = f.u, &c = f.c, &d = f.d, &across = f.across;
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
