#include "core/hand/primitive_distance.h"

#include <algorithm>
#include <cmath>

namespace gengrasp {
namespace {

// Direction of q - p when they differ, else `fallback`; `sign` flips it for inside points.
Eigen::Vector3d gradient(const Eigen::Vector3d& q, const Eigen::Vector3d& p, double sign,
                         const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d d = q - p;
  const double len = d.norm();
  if (len > 1e-300) return sign * d / len;
  return fallback;
}

}  // namespace

SurfacePoint closest_on_box(const Eigen::Vector3d& h, const Eigen::Vector3d& p) {
  SurfacePoint out;
  const bool outside = std::abs(p.x()) > h.x() || std::abs(p.y()) > h.y() || std::abs(p.z()) > h.z();
  if (outside) {
    out.p = p.cwiseMax(-h).cwiseMin(h);
    out.signed_distance = (p - out.p).norm();
    out.n = (p - out.p) / out.signed_distance;
    return out;
  }
  // Inside or on the surface: the nearest face wins.
  int k = 0;
  double best = h.x() - std::abs(p.x());
  for (int i = 1; i < 3; ++i) {
    const double gap = h[i] - std::abs(p[i]);
    if (gap < best) {
      best = gap;
      k = i;
    }
  }
  const double s = p[k] >= 0.0 ? 1.0 : -1.0;
  out.p = p;
  out.p[k] = s * h[k];
  out.n = Eigen::Vector3d::Zero();
  out.n[k] = s;
  out.signed_distance = -best;
  return out;
}

SurfacePoint closest_on_sphere(double radius, const Eigen::Vector3d& p) {
  SurfacePoint out;
  const double r = p.norm();
  out.n = r > 1e-300 ? Eigen::Vector3d(p / r) : Eigen::Vector3d::UnitZ();
  out.p = radius * out.n;
  out.signed_distance = r - radius;
  return out;
}

SurfacePoint closest_on_cylinder(double radius, double half_length, const Eigen::Vector3d& p) {
  SurfacePoint out;
  const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
  // Unit radial direction (x when on the axis).
  const Eigen::Vector3d radial =
      rho > 1e-300 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0) : Eigen::Vector3d::UnitX();
  const double zs = p.z() >= 0.0 ? 1.0 : -1.0;
  const double dr = rho - radius;
  const double dz = std::abs(p.z()) - half_length;
  if (dr > 0.0 || dz > 0.0) {
    out.p = p;
    if (dr > 0.0) out.p.head<2>() = radius * radial.head<2>();
    if (dz > 0.0) out.p.z() = zs * half_length;
    out.signed_distance = (p - out.p).norm();
    out.n = gradient(p, out.p, 1.0, radial);
    return out;
  }
  if (-dr < -dz) {  // nearer the side than the caps
    out.p = Eigen::Vector3d(radius * radial.x(), radius * radial.y(), p.z());
    out.n = radial;
    out.signed_distance = dr;
  } else {
    out.p = Eigen::Vector3d(p.x(), p.y(), zs * half_length);
    out.n = Eigen::Vector3d(0.0, 0.0, zs);
    out.signed_distance = dz;
  }
  return out;
}

double signed_distance_box(const Eigen::Vector3d& h, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p.cwiseAbs() - h;
  const double outside = d.cwiseMax(0.0).norm();
  const double inside = std::min(d.maxCoeff(), 0.0);
  return outside + inside;
}

double signed_distance_cylinder(double radius, double half_length, const Eigen::Vector3d& p) {
  const double dr = std::sqrt(p.x() * p.x() + p.y() * p.y()) - radius;
  const double dz = std::abs(p.z()) - half_length;
  const double ro = std::max(dr, 0.0), zo = std::max(dz, 0.0);
  const double outside = std::sqrt(ro * ro + zo * zo);
  const double inside = std::min(std::max(dr, dz), 0.0);
  return outside + inside;
}

}  // namespace gengrasp
