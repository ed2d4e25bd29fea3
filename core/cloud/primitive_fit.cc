#include "core/cloud/primitive_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace gengrasp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinPoints = 10;
constexpr int kRefineSteps = 6;

// Least-squares circle (D = 2) or sphere (D = 3) through the points: the
// algebraic (Kasa) fit |x|^2 = 2 c.x + k, then Gauss-Newton on the geometric
// distance (the algebraic fit is biased on the half one view sees). False for
// a degenerate fit.
template <int D>
bool fit_round(const std::vector<Eigen::Matrix<double, D, 1>>& q, Eigen::Matrix<double, D, 1>& c, double& r) {
  using Row = Eigen::Matrix<double, D + 1, 1>;
  using Normal = Eigen::Matrix<double, D + 1, D + 1>;
  Normal AtA = Normal::Zero();
  Row Atb = Row::Zero();
  for (const auto& x : q) {
    Row a;
    a << 2 * x, 1.0;
    AtA += a * a.transpose();
    Atb += a * x.squaredNorm();
  }
  const Row s = AtA.ldlt().solve(Atb);
  if (!s.allFinite()) return false;
  c = s.template head<D>();
  const double r2 = s[D] + c.squaredNorm();
  if (!(r2 > 0)) return false;
  r = std::sqrt(r2);
  for (int it = 0; it < kRefineSteps; ++it) {
    Normal JtJ = Normal::Zero();
    Row Jte = Row::Zero();
    for (const auto& x : q) {
      const Eigen::Matrix<double, D, 1> d = x - c;
      const double n = d.norm();
      if (n < 1e-12) continue;
      Row J;
      J << -d / n, -1.0;
      JtJ += J * J.transpose();
      Jte += J * (n - r);
    }
    const Row step = JtJ.ldlt().solve(-Jte);
    if (!step.allFinite()) break;
    c += step.template head<D>();
    r += step[D];
  }
  return std::isfinite(r) && r > 0 && c.allFinite();
}

}  // namespace

PrimitiveFit fit_sphere(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params) {
  PrimitiveFit f;
  Eigen::Vector3d c;
  double r = 0.0;
  if (static_cast<int>(p.size()) < kMinPoints || !fit_round<3>(p, c, r)) return f;
  f.kind = PrimitiveFit::Kind::kSphere;
  f.centre = c;
  f.radius = r;
  double sq = 0.0;
  int in = 0;
  for (const Eigen::Vector3d& x : p) {
    const double e = std::abs((x - c).norm() - r);
    sq += e * e;
    in += e <= params.tolerance;
  }
  f.rms = std::sqrt(sq / static_cast<double>(p.size()));
  f.inliers = static_cast<double>(in) / static_cast<double>(p.size());
  return f;
}

PrimitiveFit fit_resting_cylinder(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params) {
  PrimitiveFit best;
  if (static_cast<int>(p.size()) < kMinPoints || params.horizontal_axes < 1) return best;
  std::vector<Eigen::Vector2d> q(p.size());
  std::vector<double> t(p.size());
  double best_rms = INFINITY;
  for (int k = 0; k < params.horizontal_axes; ++k) {
    const double th = kPi * k / params.horizontal_axes;
    const Eigen::Vector3d u(std::cos(th), std::sin(th), 0.0);
    const Eigen::Vector3d e1(-std::sin(th), std::cos(th), 0.0);
    double t_lo = INFINITY, t_hi = -INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i) {
      q[i] = Eigen::Vector2d(p[i].dot(e1), p[i].z());
      t[i] = p[i].dot(u);
      t_lo = std::min(t_lo, t[i]);
      t_hi = std::max(t_hi, t[i]);
    }
    Eigen::Vector2d c;
    double r = 0.0;
    if (!fit_round<2>(q, c, r)) continue;
    // Radial distance for the curved surface; points on an end face (within
    // the tolerance of an end, inside the circle) are explained too.
    double sq = 0.0;
    int in = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double radial = (q[i] - c).norm();
      const double e = std::abs(radial - r);
      const bool on_end = radial <= r + params.tolerance &&
                          (t[i] - t_lo <= params.tolerance || t_hi - t[i] <= params.tolerance);
      sq += on_end ? 0.0 : e * e;
      in += e <= params.tolerance || on_end;
    }
    const double rms = std::sqrt(sq / static_cast<double>(p.size()));
    if (rms < best_rms) {
      best_rms = rms;
      best.kind = PrimitiveFit::Kind::kCylinder;
      best.axis = u;
      best.radius = r;
      best.length = t_hi - t_lo;
      best.centre = c.x() * e1 + Eigen::Vector3d(0, 0, c.y()) + 0.5 * (t_lo + t_hi) * u;
      best.rms = rms;
      best.inliers = static_cast<double>(in) / static_cast<double>(p.size());
    }
  }
  return best;
}

namespace {

// The fraction of the points within the tolerance of f's surface whose outward
// normal there points towards the camera.
double facing_fraction(const PrimitiveFit& f, const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& cam,
                       double tolerance) {
  int in = 0, facing = 0;
  for (const Eigen::Vector3d& x : p) {
    Eigen::Vector3d n = x - f.centre;
    if (f.kind == PrimitiveFit::Kind::kCylinder) n -= n.dot(f.axis) * f.axis;
    if (std::abs(n.norm() - f.radius) > tolerance) continue;
    ++in;
    facing += n.dot(cam - x) > 0;
  }
  return in > 0 ? static_cast<double>(facing) / in : 0.0;
}

}  // namespace

PrimitiveFit fit_resting_primitive(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& p_Camera,
                                   const PrimitiveFitParams& params,
                                   PrimitiveFit* sphere_out, PrimitiveFit* cylinder_out) {
  auto plausible = [&](const PrimitiveFit& f) {
    if (f.kind == PrimitiveFit::Kind::kNone) return false;
    if (f.radius < params.min_radius || f.radius > params.max_radius) return false;
    if (f.inliers < params.min_inliers || f.facing < params.min_facing) return false;
    // It rests on the table: its lowest point (centre height minus radius) near z = 0.
    return std::abs(f.centre.z() - f.radius) <= params.rest_tolerance;
  };
  PrimitiveFit sphere = fit_sphere(p, params);
  PrimitiveFit cylinder = fit_resting_cylinder(p, params);
  for (PrimitiveFit* f : {&sphere, &cylinder})
    if (f->kind != PrimitiveFit::Kind::kNone) f->facing = facing_fraction(*f, p, p_Camera, params.tolerance);
  if (sphere_out) *sphere_out = sphere;
  if (cylinder_out) *cylinder_out = cylinder;
  const bool s = plausible(sphere), c = plausible(cylinder);
  if (s && (!c || sphere.rms <= cylinder.rms)) return sphere;
  if (c) return cylinder;
  return PrimitiveFit{};
}

}  // namespace gengrasp
