#include "core/geometry/mass_properties.h"

#include <cmath>

namespace gengrasp {
namespace {

// Integral terms of one coordinate over a triangle (Eberly 2002, Sec. 3).
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double t0 = w0 + w1;
  s.f1 = t0 + w2;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}


}  // namespace

MassProperties mass_properties(const TriangleMesh& mesh) {
  MassProperties mp;
  if (mesh.triangles.empty()) return mp;
  // Integrate relative to the bounds centre for accuracy far from the origin.
  const Eigen::Vector3d o = bounds(mesh).center();
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d p0 = mesh.vertices[f[0]] - o;
    const Eigen::Vector3d p1 = mesh.vertices[f[1]] - o;
    const Eigen::Vector3d p2 = mesh.vertices[f[2]] - o;
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const double mult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                           1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  mp.volume = in[0];
  if (std::abs(mp.volume) < 1e-18) return mp;
  const Eigen::Vector3d c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);
  Eigen::Matrix3d I;
  I(0, 0) = in[5] + in[6] - mp.volume * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = in[4] + in[6] - mp.volume * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = in[4] + in[5] - mp.volume * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(in[7] - mp.volume * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(in[8] - mp.volume * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(in[9] - mp.volume * c.z() * c.x());
  mp.com = c + o;
  mp.inertia = I;
  return mp;
}

MassProperties combine(const std::vector<MassProperties>& parts) {
  MassProperties total;
  for (const auto& p : parts) {
    total.volume += p.volume;
    total.com += p.volume * p.com;
  }
  if (total.volume <= 0.0) return MassProperties{};
  total.com /= total.volume;
  for (const auto& p : parts) {
    const Eigen::Vector3d d = p.com - total.com;
    total.inertia += p.inertia + p.volume * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

}  // namespace gengrasp
