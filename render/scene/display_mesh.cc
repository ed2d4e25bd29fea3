#include "render/scene/display_mesh.h"

#include <Eigen/Geometry>  // cross

namespace gengrasp::render {

void append_mesh(DisplayMesh& a, const DisplayMesh& b) {
  const bool a_empty = a.vertices.empty();
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  const bool keep_normals = a_empty ? !b.normals.empty() : (!a.normals.empty() && !b.normals.empty());
  const bool keep_colors =
      a_empty ? !b.vertex_colors.empty() : (!a.vertex_colors.empty() && !b.vertex_colors.empty());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  if (keep_normals)
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  else
    a.normals.clear();
  if (keep_colors)
    a.vertex_colors.insert(a.vertex_colors.end(), b.vertex_colors.begin(), b.vertex_colors.end());
  else
    a.vertex_colors.clear();
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  if (a_empty) {
    a.color = b.color;
    a.opacity = b.opacity;
  }
}

std::vector<Eigen::Vector3f> compute_vertex_normals(const DisplayMesh& mesh) {
  std::vector<Eigen::Vector3f> n(mesh.vertices.size(), Eigen::Vector3f::Zero());
  const auto count = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    if (t[0] >= count || t[1] >= count || t[2] >= count) continue;
    // The cross product's length is twice the area: larger faces weigh more.
    const Eigen::Vector3f f = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) n[t[k]] += f;
  }
  for (auto& v : n) v = v.norm() > 0 ? Eigen::Vector3f(v.normalized()) : Eigen::Vector3f::UnitZ();
  return n;
}

}  // namespace gengrasp::render
