#include "core/cloud/primitive_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>

namespace gengrasp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinPoints = 10;
constexpr int kRefineSteps = 6;
constexpr int kFaceRefinePasses = 2;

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

// The q-quantile of v (reordered; not empty).
double quantile(std::vector<double>& v, double q) {
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The q-quantile of the points' heights (robust to a stray point above the top).
double height_quantile(const std::vector<Eigen::Vector3d>& p, double q) {
  std::vector<double> z(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) z[i] = p[i].z();
  return quantile(z, q);
}

bool is_standing(const PrimitiveFit& f) { return f.kind == PrimitiveFit::Kind::kCylinder && std::abs(f.axis.z()) > 0.99; }

// The outward normal of f's surface that explains x (within tolerance), or zero when x is not
// explained: for a standing cylinder its wall or its top, for a box its nearest face.
Eigen::Vector3d explaining_normal(const PrimitiveFit& f, const Eigen::Vector3d& x, double tolerance) {
  if (f.kind == PrimitiveFit::Kind::kBox) {
    const Eigen::Vector3d u = f.axis, v = Eigen::Vector3d::UnitZ().cross(u);
    const Eigen::Vector3d d = x - f.centre;
    const Eigen::Vector3d local(d.dot(u), d.dot(v), d.z());
    const Eigen::Vector3d dirs[3] = {u, v, Eigen::Vector3d::UnitZ()};
    double best = tolerance;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a)
      for (double side : {-1.0, 1.0}) {
        if (a == 2 && side < 0) continue;  // the bottom, on the table, is never seen
        const double e = std::abs(local[a] - side * 0.5 * f.size[a]);
        if (e <= best) best = e, n = side * dirs[a];
      }
    return n;
  }
  Eigen::Vector3d n = x - f.centre;
  if (f.kind == PrimitiveFit::Kind::kCylinder) {
    n -= n.dot(f.axis) * f.axis;
    if (is_standing(f)) {
      const double top = f.centre.z() + 0.5 * f.length;
      if (std::abs(x.z() - top) <= tolerance && n.norm() <= f.radius + tolerance) return Eigen::Vector3d::UnitZ();
    }
  }
  return std::abs(n.norm() - f.radius) <= tolerance ? n.normalized() : Eigen::Vector3d::Zero();
}

// The fraction of the points within the tolerance of f's surface whose outward
// normal there points towards the camera.
double facing_fraction(const PrimitiveFit& f, const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& cam,
                       double tolerance) {
  int in = 0, facing = 0;
  for (const Eigen::Vector3d& x : p) {
    const Eigen::Vector3d n = explaining_normal(f, x, tolerance);
    if (n.isZero()) continue;
    ++in;
    facing += n.dot(cam - x) > 0;
  }
  return in > 0 ? static_cast<double>(facing) / in : 0.0;
}

// rms distance to f's surface over the points it explains, and the fraction it explains.
void score_fit(PrimitiveFit& f, const std::vector<Eigen::Vector3d>& p, double tolerance,
               const std::function<double(const Eigen::Vector3d&)>& distance) {
  double sq = 0.0;
  int in = 0;
  for (const Eigen::Vector3d& x : p) {
    const double e = distance(x);
    sq += std::min(e, 10 * tolerance) * std::min(e, 10 * tolerance);
    in += e <= tolerance;
  }
  f.rms = std::sqrt(sq / static_cast<double>(p.size()));
  f.inliers = static_cast<double>(in) / static_cast<double>(p.size());
}

}  // namespace

PrimitiveFit fit_standing_cylinder(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params) {
  PrimitiveFit f;
  if (static_cast<int>(p.size()) < kMinPoints) return f;
  // The top: the 99th percentile of the heights, then the median of the points near it (the
  // percentile sits in the noise's tail, 2 mm above the face in the simulated camera).
  double top = height_quantile(p, 0.99);
  std::vector<double> near_top;
  for (const Eigen::Vector3d& x : p)
    if (std::abs(x.z() - top) <= 3 * params.tolerance) near_top.push_back(x.z());
  if (static_cast<double>(near_top.size()) >= 0.05 * static_cast<double>(p.size())) top = quantile(near_top, 0.5);
  std::vector<Eigen::Vector2d> wall;
  for (const Eigen::Vector3d& x : p)
    if (x.z() < top - 2 * params.tolerance) wall.push_back(x.head<2>());
  Eigen::Vector2d c;
  double r = 0.0;
  if (static_cast<int>(wall.size()) < kMinPoints || !fit_round<2>(wall, c, r)) return f;
  f.kind = PrimitiveFit::Kind::kCylinder;
  f.axis = Eigen::Vector3d::UnitZ();
  f.radius = r;
  f.length = top;
  f.centre = Eigen::Vector3d(c.x(), c.y(), 0.5 * top);
  const double tol = params.tolerance;
  score_fit(f, p, tol, [&](const Eigen::Vector3d& x) {
    const double radial = (x.head<2>() - c).norm();
    const double on_top = radial <= r + tol ? std::abs(x.z() - top) : INFINITY;
    return std::min(std::abs(radial - r) + std::max(0.0, x.z() - top), on_top);
  });
  return f;
}

PrimitiveFit fit_resting_box(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params) {
  PrimitiveFit best;
  if (static_cast<int>(p.size()) < kMinPoints || params.box_yaws < 1) return best;
  const double top = height_quantile(p, 0.99);
  const double tol = params.tolerance;
  std::vector<double> along_u(p.size()), along_v(p.size());
  std::vector<double> face_points[5], top_u, top_v;
  for (int k = 0; k < params.box_yaws; ++k) {
    const double th = 0.5 * kPi * k / params.box_yaws;
    const Eigen::Vector3d u(std::cos(th), std::sin(th), 0.0), v(-std::sin(th), std::cos(th), 0.0);
    // The extents from the 1st and 99th percentiles: a few stray points (pixels mixing the
    // object's edge with what lies behind it) would move the faces off the points.
    for (std::size_t i = 0; i < p.size(); ++i) along_u[i] = p[i].dot(u), along_v[i] = p[i].dot(v);
    // Then each seen face (5% of the points or more nearest it, within 3 tolerances) moved to
    // the median of its points: a percentile sits in the noise's tail, a face's median on it.
    double face[5] = {quantile(along_u, 0.01), quantile(along_u, 0.99), quantile(along_v, 0.01),
                      quantile(along_v, 0.99), top};
    auto coordinate = [&](std::size_t i, int f) { return f < 2 ? along_u[i] : f < 4 ? along_v[i] : p[i].z(); };
    for (int pass = 0; pass < kFaceRefinePasses; ++pass) {
      for (std::vector<double>& g : face_points) g.clear();
      for (std::size_t i = 0; i < p.size(); ++i) {
        int nearest = 0;
        for (int f = 1; f < 5; ++f)
          if (std::abs(coordinate(i, f) - face[f]) < std::abs(coordinate(i, nearest) - face[nearest])) nearest = f;
        if (std::abs(coordinate(i, nearest) - face[nearest]) <= 3 * tol) face_points[nearest].push_back(coordinate(i, nearest));
      }
      for (int f = 0; f < 5; ++f)
        if (static_cast<double>(face_points[f].size()) >= 0.05 * static_cast<double>(p.size()))
          face[f] = quantile(face_points[f], 0.5);
    }
    // A side the view does not see ends where the top's points end (the top seen from above
    // shows the box's whole footprint; the 1st percentile of all points cuts into it).
    top_u.clear(), top_v.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(p[i].z() - face[4]) <= tol) top_u.push_back(along_u[i]), top_v.push_back(along_v[i]);
    if (static_cast<double>(top_u.size()) >= 0.05 * static_cast<double>(p.size())) {
      const double min_seen = 0.05 * static_cast<double>(p.size());
      if (static_cast<double>(face_points[0].size()) < min_seen) face[0] = std::min(face[0], quantile(top_u, 0.002));
      if (static_cast<double>(face_points[1].size()) < min_seen) face[1] = std::max(face[1], quantile(top_u, 0.998));
      if (static_cast<double>(face_points[2].size()) < min_seen) face[2] = std::min(face[2], quantile(top_v, 0.002));
      if (static_cast<double>(face_points[3].size()) < min_seen) face[3] = std::max(face[3], quantile(top_v, 0.998));
    }
    const double a_lo = face[0], a_hi = face[1], b_lo = face[2], b_hi = face[3], box_top = face[4];
    PrimitiveFit f;
    f.kind = PrimitiveFit::Kind::kBox;
    f.axis = u;
    f.size = Eigen::Vector3d(a_hi - a_lo, b_hi - b_lo, box_top);
    f.centre = 0.5 * (a_lo + a_hi) * u + 0.5 * (b_lo + b_hi) * v + Eigen::Vector3d(0, 0, 0.5 * box_top);
    score_fit(f, p, tol, [&](const Eigen::Vector3d& x) {
      const double a = x.dot(u), b = x.dot(v);
      return std::min({std::abs(a - a_lo), std::abs(a - a_hi), std::abs(b - b_lo), std::abs(b - b_hi), std::abs(x.z() - box_top)});
    });
    if (best.kind == PrimitiveFit::Kind::kNone || f.inliers > best.inliers ||
        (f.inliers == best.inliers && f.rms < best.rms))
      best = f;
  }
  return best;
}

PrimitiveFit fit_resting_primitive(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& p_Camera,
                                   const PrimitiveFitParams& params,
                                   PrimitiveFit* sphere_out, PrimitiveFit* cylinder_out,
                                   PrimitiveFit* standing_out, PrimitiveFit* box_out) {
  double lowest = INFINITY;
  for (const Eigen::Vector3d& x : p) lowest = std::min(lowest, x.z());
  auto plausible = [&](const PrimitiveFit& f) {
    if (f.kind == PrimitiveFit::Kind::kNone) return false;
    if (f.inliers < params.min_inliers || f.facing < params.min_facing) return false;
    if (f.kind == PrimitiveFit::Kind::kBox) {
      const double side_lo = std::min(f.size.x(), f.size.y()), side_hi = std::max({f.size.x(), f.size.y(), f.size.z()});
      return side_lo >= params.min_box_side && f.size.z() >= 0.5 * params.min_box_side && side_hi <= params.max_box_side &&
             lowest <= params.stand_height;
    }
    if (f.radius < params.min_radius || f.radius > params.max_radius) return false;
    if (is_standing(f)) return lowest <= params.stand_height;
    // It rests on the table: its lowest point (centre height minus radius) near z = 0.
    return std::abs(f.centre.z() - f.radius) <= params.rest_tolerance;
  };
  PrimitiveFit sphere = fit_sphere(p, params);
  PrimitiveFit cylinder = fit_resting_cylinder(p, params);
  PrimitiveFit standing = params.standing_cylinders ? fit_standing_cylinder(p, params) : PrimitiveFit{};
  PrimitiveFit box = params.boxes ? fit_resting_box(p, params) : PrimitiveFit{};
  for (PrimitiveFit* f : {&sphere, &cylinder, &standing, &box})
    if (f->kind != PrimitiveFit::Kind::kNone) f->facing = facing_fraction(*f, p, p_Camera, params.tolerance);
  if (sphere_out) *sphere_out = sphere;
  if (cylinder_out) *cylinder_out = cylinder;
  if (standing_out) *standing_out = standing;
  if (box_out) *box_out = box;
  const PrimitiveFit* chosen = nullptr;
  for (const PrimitiveFit* f : {&sphere, &cylinder, &standing, &box})
    if (plausible(*f) && (!chosen || f->rms < chosen->rms)) chosen = f;
  return chosen ? *chosen : PrimitiveFit{};
}

}  // namespace gengrasp
