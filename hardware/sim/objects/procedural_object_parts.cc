#include "hardware/sim/objects/procedural_object_parts.h"

#include <cmath>
#include <utility>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_topology.h"

namespace gengrasp::sim::parts {

void require(bool ok, const std::string& where, const std::string& what) {
  if (!ok) throw InputError(where, what);
}

Eigen::Vector3d on_circle(double r, double theta, double z) {
  return {r * std::cos(theta), r * std::sin(theta), z};
}

void add_circle(std::vector<Eigen::Vector3d>& pts, double r, double z, int n) {
  for (int i = 0; i < n; ++i) pts.push_back(on_circle(r, 2 * kPi * i / n, z));
}

TriangleMesh frustum_piece(double r0, double z0, double r1, double z1) {
  std::vector<Eigen::Vector3d> pts;
  add_circle(pts, r0, z0, 32);
  add_circle(pts, r1, z1, 32);
  return convex_hull(pts);
}

TriangleMesh outward(TriangleMesh mesh) {
  if (mass_properties(mesh).volume < 0) flip_winding(mesh);
  return mesh;
}

TriangleMesh arc_tube(double cx, double cz, double ra, double a0, double a1, double rt, int steps, int sides) {
  auto centre = [&](double a) { return Eigen::Vector3d(cx + ra * std::cos(a), 0, cz + ra * std::sin(a)); };
  TriangleMesh m;
  for (int s = 0; s <= steps; ++s) {
    const double a = a0 + (a1 - a0) * s / steps;
    const Eigen::Vector3d c = centre(a);
    const Eigen::Vector3d radial(std::cos(a), 0, std::sin(a));
    for (int k = 0; k < sides; ++k) {
      const double b = 2 * kPi * k / sides;
      m.vertices.push_back(c + rt * (std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitY()));
    }
  }
  // Tube walls: the arc runs counter-clockwise in the xz-plane seen from -y.
  for (int s = 0; s < steps; ++s)
    for (int k = 0; k < sides; ++k) {
      const int a = s * sides + k, b = s * sides + (k + 1) % sides;
      const int c = a + sides, d = b + sides;
      m.triangles.emplace_back(a, c, b);
      m.triangles.emplace_back(b, c, d);
    }
  const int first = static_cast<int>(m.vertices.size());
  m.vertices.push_back(centre(a0));
  m.vertices.push_back(centre(a1));
  for (int k = 0; k < sides; ++k) {
    const int k1 = (k + 1) % sides;
    m.triangles.emplace_back(first, k, k1);
    m.triangles.emplace_back(first + 1, steps * sides + k1, steps * sides + k);
  }
  // Orientation depends on the sweep direction: flip when inside out.
  return outward(std::move(m));
}

std::vector<TriangleMesh> arc_tube_pieces(double cx, double cz, double ra, double a0, double a1, double rt,
                                     int segs) {
  std::vector<TriangleMesh> pieces;
  for (int s = 0; s < segs; ++s) {
    std::vector<Eigen::Vector3d> pts;
    for (double a : {a0 + (a1 - a0) * s / segs, a0 + (a1 - a0) * (s + 1) / segs}) {
      const Eigen::Vector3d c(cx + ra * std::cos(a), 0, cz + ra * std::sin(a));
      const Eigen::Vector3d radial(std::cos(a), 0, std::sin(a));
      for (int k = 0; k < 12; ++k) {
        const double b = 2 * kPi * k / 12;
        pts.push_back(c + rt * (std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitY()));
      }
    }
    pieces.push_back(convex_hull(pts));
  }
  return pieces;
}

TriangleMesh lathe_loop(const std::vector<Eigen::Vector2d>& loop, int segments) {
  // The open lathe of the loop closed on its first point: the last ring is
  // computed exactly as the first, so welding exact duplicates closes it.
  std::vector<Eigen::Vector2d> profile = loop;
  profile.push_back(loop.front());
  return outward(weld_vertices(lathe(profile, segments), 0.0));
}

std::vector<TriangleMesh> wall_pieces(const Eigen::Vector2d& out0, const Eigen::Vector2d& out1,
                                 const Eigen::Vector2d& in0, const Eigen::Vector2d& in1, int sectors) {
  const int sub = kSegments / sectors;  // lathe steps per sector
  std::vector<TriangleMesh> pieces;
  for (int s = 0; s < sectors; ++s) {
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k <= sub; ++k) {
      const double t = 2 * kPi * (s * sub + k) / kSegments;
      pts.push_back(on_circle(out0.x(), t, out0.y()));
      pts.push_back(on_circle(out1.x(), t, out1.y()));
    }
    for (int j : {s * sub, (s + 1) * sub}) {
      const double t = 2 * kPi * j / kSegments;
      pts.push_back(on_circle(in0.x(), t, in0.y()));
      pts.push_back(on_circle(in1.x(), t, in1.y()));
    }
    pieces.push_back(convex_hull(pts));
  }
  return pieces;
}

TriangleMesh rod(const Eigen::Vector3d& p0, double r0, const Eigen::Vector3d& p1, double r1, int sides) {
  const Eigen::Vector3d axis = (p1 - p0).normalized();
  // Any unit vector not along the axis, then two normals spanning the circles.
  const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = axis.cross(helper).normalized(), v = axis.cross(u);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < sides; ++k) {
    const double b = 2 * kPi * k / sides;
    const Eigen::Vector3d d = std::cos(b) * u + std::sin(b) * v;
    pts.push_back(p0 + r0 * d);
    pts.push_back(p1 + r1 * d);
  }
  return convex_hull(pts);
}

TriangleMesh extrude_band_x(const std::vector<Eigen::Vector2d>& outer, const std::vector<Eigen::Vector2d>& inner,
                       double x0, double x1) {
  const int n = static_cast<int>(outer.size());
  TriangleMesh m;
  // Vertex (end e, side s, point i): e in {x0, x1}, s in {outer, inner}.
  auto id = [n](int e, int s, int i) { return (2 * e + s) * n + i; };
  for (double x : {x0, x1})
    for (const auto* line : {&outer, &inner})
      for (const auto& q : *line) m.vertices.emplace_back(x, q.x(), q.y());
  // The cross-section's boundary: along outer, back along inner.
  std::vector<std::pair<int, int>> loop;  // (side, point)
  for (int i = 0; i < n; ++i) loop.emplace_back(0, i);
  for (int i = n - 1; i >= 0; --i) loop.emplace_back(1, i);
  const int L = static_cast<int>(loop.size());
  for (int k = 0; k < L; ++k) {
    const auto [sa, ia] = loop[k];
    const auto [sb, ib] = loop[(k + 1) % L];
    m.triangles.emplace_back(id(0, sa, ia), id(0, sb, ib), id(1, sb, ib));
    m.triangles.emplace_back(id(0, sa, ia), id(1, sb, ib), id(1, sa, ia));
  }
  // End caps: quads between consecutive point pairs, facing -x at x0, +x at x1.
  for (int i = 0; i + 1 < n; ++i) {
    m.triangles.emplace_back(id(1, 0, i), id(1, 0, i + 1), id(1, 1, i + 1));
    m.triangles.emplace_back(id(1, 0, i), id(1, 1, i + 1), id(1, 1, i));
    m.triangles.emplace_back(id(0, 0, i), id(0, 1, i + 1), id(0, 0, i + 1));
    m.triangles.emplace_back(id(0, 0, i), id(0, 1, i), id(0, 1, i + 1));
  }
  return outward(std::move(m));
}

}  // namespace gengrasp::sim::parts
