#include "core/geometry/triangle_mesh.h"

#include <algorithm>
#include <utility>

namespace gengrasp {

Eigen::AlignedBox3d bounds(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box;
}

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) { return bounds(mesh.vertices); }

double mesh_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    area += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
  }
  return area;
}

TriangleMesh transform_mesh(const Pose& X_AB, const TriangleMesh& mesh_B) {
  TriangleMesh out = mesh_B;
  for (Eigen::Vector3d& v : out.vertices) v = X_AB * v;
  if (X_AB.linear().determinant() < 0.0) flip_winding(out);
  return out;
}

void flip_winding(TriangleMesh& mesh) {
  for (Eigen::Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
}

void append_mesh(TriangleMesh& a, const TriangleMesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const Eigen::Vector3i& t : b.triangles) a.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

TriangleMesh make_box_mesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Two triangles per face, outward winding.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

double lowest_z(const TriangleMesh& mesh_M, const Pose& X_WM) {
  double z = 1e300;
  for (const Eigen::Vector3d& v : mesh_M.vertices) z = std::min(z, (X_WM * v).z());
  return z;
}

}  // namespace gengrasp
