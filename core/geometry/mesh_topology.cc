#include "core/geometry/mesh_topology.h"

#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace gengrasp {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// A convex hull whose edges are shared with other hulls falls apart into open
// groups when only unshared edges join faces. Groups that are open along a
// common edge and lie on the inner side of each other's face planes are parts
// of one convex piece: join them (union-find over faces, `parent`).
void join_open_convex_groups(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& normal,
                             std::vector<int>& parent) {
  const int nf = static_cast<int>(mesh.triangles.size());
  const double tol = 1e-5 * std::max(1e-9, bounds(mesh).sizes().norm());
  for (bool changed = true; changed;) {
    changed = false;
    std::map<int, std::vector<int>> groups;  // root -> faces
    for (int f = 0; f < nf; ++f) groups[find_root(parent, f)].push_back(f);
    // Open edges of each group: directed edges whose reverse the group lacks.
    std::map<std::pair<int, int>, std::vector<int>> open_edge_groups;  // undirected edge -> groups
    for (const auto& [root, faces] : groups) {
      std::set<std::pair<int, int>> directed;
      for (int f : faces)
        for (int k = 0; k < 3; ++k) directed.insert({mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]});
      for (const auto& [a, b] : directed)
        if (!directed.count({b, a})) open_edge_groups[{std::min(a, b), std::max(a, b)}].push_back(root);
    }
    auto outside = [&](int ga, int gb) {  // some vertex of gb beyond a face plane of ga
      for (int f : groups[ga]) {
        const Eigen::Vector3d& p = mesh.vertices[mesh.triangles[f][0]];
        for (int g : groups[gb])
          for (int k = 0; k < 3; ++k)
            if (normal[f].dot(mesh.vertices[mesh.triangles[g][k]] - p) > tol) return true;
      }
      return false;
    };
    auto back_to_back = [&](int ga, int gb) {  // coplanar faces facing away: two solids touching
      for (int f : groups[ga])
        for (int g : groups[gb])
          if (normal[f].dot(normal[g]) < -0.999 &&
              std::abs(normal[f].dot(mesh.vertices[mesh.triangles[g][0]] - mesh.vertices[mesh.triangles[f][0]])) < tol)
            return true;
      return false;
    };
    std::set<int> merged;  // groups changed in this pass are looked at again in the next
    for (const auto& [edge, roots] : open_edge_groups)
      for (size_t i = 0; i < roots.size(); ++i)
        for (size_t j = i + 1; j < roots.size(); ++j) {
          const int a = roots[i], b = roots[j];
          if (a == b || merged.count(a) || merged.count(b) || outside(a, b) || outside(b, a) ||
              back_to_back(a, b))
            continue;
          parent[std::max(a, b)] = std::min(a, b);
          merged.insert(a);
          merged.insert(b);
          changed = true;
        }
  }
}

}  // namespace

TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance) {
  TriangleMesh out;
  std::vector<int> remap(mesh.vertices.size());
  if (tolerance <= 0.0) {
    std::map<std::tuple<double, double, double>, int> index;
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const auto& v = mesh.vertices[i];
      auto [it, inserted] =
          index.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(out.vertices.size()));
      if (inserted) out.vertices.push_back(v);
      remap[i] = it->second;
    }
  } else {
    // Grid hashing: a vertex merges with an earlier one within tolerance in
    // its own or a neighbouring cell.
    std::unordered_map<long long, std::vector<int>> grid;
    auto key = [](long long x, long long y, long long z) {
      return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
    };
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d& v = mesh.vertices[i];
      const long long cx = static_cast<long long>(std::floor(v.x() / tolerance));
      const long long cy = static_cast<long long>(std::floor(v.y() / tolerance));
      const long long cz = static_cast<long long>(std::floor(v.z() / tolerance));
      int found = -1;
      for (long long dx = -1; dx <= 1 && found < 0; ++dx)
        for (long long dy = -1; dy <= 1 && found < 0; ++dy)
          for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
            auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
            if (it == grid.end()) continue;
            for (int j : it->second)
              if ((out.vertices[j] - v).norm() <= tolerance) {
                found = j;
                break;
              }
          }
      if (found < 0) {
        found = static_cast<int>(out.vertices.size());
        out.vertices.push_back(v);
        grid[key(cx, cy, cz)].push_back(found);
      }
      remap[i] = found;
    }
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    out.triangles.push_back(g);
  }
  return out;
}

TriangleMesh remove_degenerate_triangles(const TriangleMesh& mesh) {
  std::vector<char> used(mesh.vertices.size(), 0);
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    if ((mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).squaredNorm() <= 0.0) continue;
    kept.push_back(t);
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  std::vector<int> compact(mesh.vertices.size(), -1);
  TriangleMesh out;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!used[i]) continue;
    compact[i] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(mesh.vertices[i]);
  }
  out.triangles.reserve(kept.size());
  for (const Eigen::Vector3i& t : kept) out.triangles.emplace_back(compact[t[0]], compact[t[1]], compact[t[2]]);
  return out;
}

EdgeReport check_edges(const TriangleMesh& mesh) {
  // Count each undirected edge, and each direction separately.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (lo,hi) -> (#lo->hi, #hi->lo)
  for (const auto& f : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      auto& c = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? c.first : c.second)++;
    }
  EdgeReport r;
  r.edges = static_cast<int>(edges.size());
  for (const auto& [edge, c] : edges) {
    const int n = c.first + c.second;
    if (n == 1)
      ++r.boundary_edges;
    else if (n > 2)
      ++r.nonmanifold_edges;
    else if (c.first != 1)
      ++r.misoriented_edges;
  }
  return r;
}

bool is_closed(const TriangleMesh& mesh) { return !mesh.empty() && check_edges(mesh).watertight(); }

std::vector<TriangleMesh> connected_components(const TriangleMesh& mesh) {
  const int nf = static_cast<int>(mesh.triangles.size());
  std::vector<Eigen::Vector3d> normal(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& F = mesh.triangles[f];
    const Eigen::Vector3d n = (mesh.vertices[F[1]] - mesh.vertices[F[0]]).cross(mesh.vertices[F[2]] - mesh.vertices[F[0]]);
    normal[f] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
  // Faces around each undirected edge.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() != 2) continue;  // boundary or shared by several pieces
    if (normal[faces[0]].dot(normal[faces[1]]) < -0.999) continue;  // back to back
    const int a = find_root(parent, faces[0]), b = find_root(parent, faces[1]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  join_open_convex_groups(mesh, normal, parent);
  std::map<int, int> piece_of_root;
  std::vector<TriangleMesh> pieces;
  std::vector<std::unordered_map<int, int>> local;
  for (int f = 0; f < nf; ++f) {
    const int root = find_root(parent, f);
    auto [it, inserted] = piece_of_root.emplace(root, static_cast<int>(pieces.size()));
    if (inserted) {
      pieces.emplace_back();
      local.emplace_back();
    }
    TriangleMesh& piece = pieces[it->second];
    auto& map = local[it->second];
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      auto [vit, vnew] = map.emplace(v, static_cast<int>(piece.vertices.size()));
      if (vnew) piece.vertices.push_back(mesh.vertices[v]);
      g[k] = vit->second;
    }
    piece.triangles.push_back(g);
  }
  return pieces;
}

}  // namespace gengrasp
