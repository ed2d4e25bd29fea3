#include "core/hand/triangle_mesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>

namespace gengrasp {

Eigen::AlignedBox3d mesh_bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  return box;
}

double mesh_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    area += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
  }
  return area;
}

double mesh_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

TriangleMesh weld_vertices(const TriangleMesh& mesh) {
  // Exact positions as keys: files repeat the same numbers for a shared vertex.
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(mesh.vertices.size(), -1);
  TriangleMesh out;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const auto [it, inserted] =
        index_of.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.push_back(v);
    remap[i] = it->second;
  }
  std::vector<char> used(out.vertices.size(), 0);
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3i w(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    const Eigen::Vector3d& a = out.vertices[w[0]];
    if ((out.vertices[w[1]] - a).cross(out.vertices[w[2]] - a).squaredNorm() <= 0.0) continue;
    tris.push_back(w);
    used[w[0]] = used[w[1]] = used[w[2]] = 1;
  }
  // Compact away vertices no triangle uses.
  std::vector<int> compact(out.vertices.size(), -1);
  TriangleMesh result;
  for (size_t i = 0; i < out.vertices.size(); ++i) {
    if (!used[i]) continue;
    compact[i] = static_cast<int>(result.vertices.size());
    result.vertices.push_back(out.vertices[i]);
  }
  result.triangles.reserve(tris.size());
  for (const Eigen::Vector3i& t : tris)
    result.triangles.emplace_back(compact[t[0]], compact[t[1]], compact[t[2]]);
  return result;
}

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  // Directed edge (from, to) -> count; closed means each appears once with its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  const auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int e = 0; e < 3; ++e)
      if (++directed[key(t[e], t[(e + 1) % 3])] > 1) return false;
  for (const auto& [k, count] : directed) {
    const int a = static_cast<int>(k >> 32);
    const int b = static_cast<int>(k & 0xffffffffu);
    if (directed.find(key(b, a)) == directed.end()) return false;
  }
  return true;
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

}  // namespace gengrasp
