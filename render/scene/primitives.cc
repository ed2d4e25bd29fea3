#include "render/scene/primitives.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gengrasp::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A circle of a surface of revolution around z: its radius and height, and the
// (radial, z) components of the surface normal there.
struct Ring {
  double r, z, nr, nz;
};

// Sweeps rings (ordered from -z to +z) around the z axis. Consecutive rings at
// the same position (a crease) are not joined; rings of radius 0 close a cap.
DisplayMesh lathe(const std::vector<Ring>& rings, int slices, const Color& color) {
  slices = std::max(slices, 3);
  DisplayMesh m;
  m.color = color;
  const int per_ring = slices + 1;  // the seam vertex is repeated
  for (const Ring& ring : rings) {
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * kPi * (j % slices) / slices;
      const double c = std::cos(phi), s = std::sin(phi);
      m.vertices.emplace_back(static_cast<float>(ring.r * c), static_cast<float>(ring.r * s),
                              static_cast<float>(ring.z));
      m.normals.emplace_back(Eigen::Vector3d(ring.nr * c, ring.nr * s, ring.nz).normalized().cast<float>());
    }
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const Ring& a = rings[i];
    const Ring& b = rings[i + 1];
    if (a.r == b.r && a.z == b.z) continue;  // crease: same circle, different normals
    const auto base_a = static_cast<std::uint32_t>(i * per_ring);
    const auto base_b = static_cast<std::uint32_t>((i + 1) * per_ring);
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a0 = base_a + j, a1 = base_a + j + 1;
      const std::uint32_t b0 = base_b + j, b1 = base_b + j + 1;
      if (a.r > 0) m.triangles.push_back({a0, a1, b1});
      if (b.r > 0) m.triangles.push_back({a0, b1, b0});
    }
  }
  return m;
}

// Rings of a sphere's surface between polar angles theta0 > theta1 (pi is the
// bottom pole), shifted along z by dz.
void sphere_rings(double radius, double theta0, double theta1, int steps, double dz,
                  std::vector<Ring>& out) {
  for (int i = 0; i <= steps; ++i) {
    const double th = theta0 + (theta1 - theta0) * i / steps;
    const double s = (i == 0 && theta0 == kPi) || (i == steps && theta1 == 0.0) ? 0.0 : std::sin(th);
    out.push_back({radius * s, radius * std::cos(th) + dz, std::sin(th), std::cos(th)});
  }
}

}  // namespace

DisplayMesh make_box(const Eigen::Vector3d& size, const Color& color) {
  DisplayMesh m;
  m.color = color;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // keeps u x v == n
      u = u.cwiseProduct(h);
      v = v.cwiseProduct(h);
      const Eigen::Vector3f c = n.cwiseProduct(h);
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      const Eigen::Vector3f corners[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
      for (const Eigen::Vector3f& p : corners) {
        m.vertices.push_back(p);
        m.normals.push_back(n);
      }
      m.triangles.push_back({base, base + 1, base + 2});
      m.triangles.push_back({base, base + 2, base + 3});
    }
  }
  return m;
}

DisplayMesh make_sphere(double radius, const Color& color, const Tessellation& t) {
  std::vector<Ring> rings;
  sphere_rings(radius, kPi, 0.0, std::max(t.stacks, 2), 0.0, rings);
  return lathe(rings, t.slices, color);
}

DisplayMesh make_cylinder(double radius, double length, const Color& color,
                           const Tessellation& t) {
  const double h = 0.5 * length;
  const std::vector<Ring> rings{{0, -h, 0, -1}, {radius, -h, 0, -1}, {radius, -h, 1, 0},
                                {radius, h, 1, 0}, {radius, h, 0, 1},   {0, h, 0, 1}};
  return lathe(rings, t.slices, color);
}

DisplayMesh make_capsule(double radius, double length, const Color& color,
                          const Tessellation& t) {
  const int half = std::max(t.stacks / 2, 1);
  std::vector<Ring> rings;
  sphere_rings(radius, kPi, kPi / 2, half, -0.5 * length, rings);
  sphere_rings(radius, kPi / 2, 0.0, half, 0.5 * length, rings);
  return lathe(rings, t.slices, color);
}

DisplayMesh make_cone(double radius, double length, const Color& color, const Tessellation& t) {
  const double slant = std::hypot(radius, length);
  const double nr = length / slant, nz = radius / slant;
  const std::vector<Ring> rings{
      {0, 0, 0, -1}, {radius, 0, 0, -1}, {radius, 0, nr, nz}, {0, length, nr, nz}};
  return lathe(rings, t.slices, color);
}

DisplayMesh make_arrow_mesh(const Arrow& arrow, const Tessellation& t) {
  const Eigen::Vector3d d = arrow.head - arrow.tail;
  const double length = d.norm();
  DisplayMesh m;
  m.color = arrow.color;
  m.opacity = arrow.opacity;
  if (!(length > 1e-12)) return m;
  const double rs = arrow.shaft_radius > 0 ? arrow.shaft_radius : 0.04 * length;
  const double head_length = std::min(arrow.head_length_ratio * rs, 0.5 * length);
  const double head_radius = arrow.head_radius_ratio * rs;
  const double shaft_length = length - head_length;
  Pose X_AS = Pose::Identity();  // shaft cylinder, centred on its own axis
  X_AS.translation() = Eigen::Vector3d(0, 0, 0.5 * shaft_length);
  Pose X_AC = Pose::Identity();  // cone base at the end of the shaft
  X_AC.translation() = Eigen::Vector3d(0, 0, shaft_length);
  DisplayMesh local = transform_mesh(X_AS, make_cylinder(rs, shaft_length, arrow.color, t));
  append_mesh(local, transform_mesh(X_AC, make_cone(head_radius, head_length, arrow.color, t)));
  Pose X_NA = Pose::Identity();  // arrow frame (z along the arrow) in the node
  X_NA.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  X_NA.translation() = arrow.tail;
  m = transform_mesh(X_NA, local);
  m.color = arrow.color;
  m.opacity = arrow.opacity;
  return m;
}

DisplayMesh make_frame_mesh(const CoordinateFrame& frame, const Tessellation& t) {
  DisplayMesh m;
  const Color axis_colors[3] = {colors::kRed, colors::kGreen, colors::kBlue};
  for (int i = 0; i < 3; ++i) {
    Arrow a;
    a.head = frame.axis_length * Eigen::Vector3d::Unit(i);
    a.shaft_radius = frame.shaft_radius > 0 ? frame.shaft_radius : 0.04 * frame.axis_length;
    a.color = axis_colors[i];
    DisplayMesh axis = make_arrow_mesh(a, t);
    axis.vertex_colors.assign(axis.vertices.size(), axis_colors[i]);
    append_mesh(m, axis);
  }
  m.opacity = frame.opacity;
  return m;
}

DisplayMesh transform_mesh(const Pose& X_AB, const DisplayMesh& mesh_B) {
  DisplayMesh m = mesh_B;
  const Eigen::Matrix3f R = X_AB.linear().cast<float>();
  const Eigen::Vector3f p = X_AB.translation().cast<float>();
  for (auto& v : m.vertices) v = R * v + p;
  for (auto& n : m.normals) n = R * n;
  return m;
}

}  // namespace gengrasp::render
