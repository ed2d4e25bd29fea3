#include "hardware/sim/tri_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>

#include "core/common/error.h"

namespace gengrasp::sim {
namespace {

void collect_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                  const Eigen::Vector3d& scale, TriMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      const aiVector3D v = X * m->mVertices[i];
      out.vertices.emplace_back(v.x * scale.x(), v.y * scale.y(), v.z * scale.z());
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                             base + static_cast<int>(face.mIndices[1]),
                             base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect_node(scene, node->mChildren[c], X, scale, out);
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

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


// A convex hull whose edges are shared with other hulls falls apart into open
// groups when only unshared edges join faces. Groups that are open along a
// common edge and lie on the inner side of each other's face planes are parts
// of one convex piece: join them (union-find over faces, `parent`).
void join_open_convex_groups(const TriMesh& mesh, const std::vector<Eigen::Vector3d>& normal,
                             std::vector<int>& parent) {
  const int nf = static_cast<int>(mesh.faces.size());
  const double tol = 1e-5 * std::max(1e-9, bounds(mesh).size().norm());
  for (bool changed = true; changed;) {
    changed = false;
    std::map<int, std::vector<int>> groups;  // root -> faces
    for (int f = 0; f < nf; ++f) groups[find_root(parent, f)].push_back(f);
    // Open edges of each group: directed edges whose reverse the group lacks.
    std::map<std::pair<int, int>, std::vector<int>> open_edge_groups;  // undirected edge -> groups
    for (const auto& [root, faces] : groups) {
      std::set<std::pair<int, int>> directed;
      for (int f : faces)
        for (int k = 0; k < 3; ++k) directed.insert({mesh.faces[f][k], mesh.faces[f][(k + 1) % 3]});
      for (const auto& [a, b] : directed)
        if (!directed.count({b, a})) open_edge_groups[{std::min(a, b), std::max(a, b)}].push_back(root);
    }
    auto outside = [&](int ga, int gb) {  // some vertex of gb beyond a face plane of ga
      for (int f : groups[ga]) {
        const Eigen::Vector3d& p = mesh.vertices[mesh.faces[f][0]];
        for (int g : groups[gb])
          for (int k = 0; k < 3; ++k)
            if (normal[f].dot(mesh.vertices[mesh.faces[g][k]] - p) > tol) return true;
      }
      return false;
    };
    auto back_to_back = [&](int ga, int gb) {  // coplanar faces facing away: two solids touching
      for (int f : groups[ga])
        for (int g : groups[gb])
          if (normal[f].dot(normal[g]) < -0.999 &&
              std::abs(normal[f].dot(mesh.vertices[mesh.faces[g][0]] - mesh.vertices[mesh.faces[f][0]])) < tol)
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

TriMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(path)) throw InputError(path, "mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  TriMesh mesh;
  collect_node(scene, scene->mRootNode, aiMatrix4x4(), scale, mesh);
  mesh = weld_vertices(mesh, 0.0);
  if (mesh.faces.empty()) throw InputError(path, "mesh holds no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw InputError(path, "mesh has non-finite vertex coordinates");
  return mesh;
}

TriMesh weld_vertices(const TriMesh& mesh, double tolerance) {
  TriMesh out;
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
  out.faces.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    out.faces.push_back(g);
  }
  return out;
}

void append_mesh(TriMesh& a, const TriMesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& f : b.faces) a.faces.push_back(f + Eigen::Vector3i::Constant(base));
}

TriMesh transformed(const TriMesh& mesh, const Pose& X) {
  TriMesh out = mesh;
  for (auto& v : out.vertices) v = X * v;
  return out;
}

Bounds bounds(const std::vector<Eigen::Vector3d>& points) {
  Bounds b;
  for (const auto& p : points) b.add(p);
  return b;
}

Bounds bounds(const TriMesh& mesh) { return bounds(mesh.vertices); }

EdgeReport check_edges(const TriMesh& mesh) {
  // Count each undirected edge, and each direction separately.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (lo,hi) -> (#lo->hi, #hi->lo)
  for (const auto& f : mesh.faces)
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

std::vector<TriMesh> connected_components(const TriMesh& mesh) {
  const int nf = static_cast<int>(mesh.faces.size());
  std::vector<Eigen::Vector3d> normal(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& F = mesh.faces[f];
    const Eigen::Vector3d n = (mesh.vertices[F[1]] - mesh.vertices[F[0]]).cross(mesh.vertices[F[2]] - mesh.vertices[F[0]]);
    normal[f] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  }
  // Faces around each undirected edge.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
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
  std::vector<TriMesh> pieces;
  std::vector<std::unordered_map<int, int>> local;
  for (int f = 0; f < nf; ++f) {
    const int root = find_root(parent, f);
    auto [it, inserted] = piece_of_root.emplace(root, static_cast<int>(pieces.size()));
    if (inserted) {
      pieces.emplace_back();
      local.emplace_back();
    }
    TriMesh& piece = pieces[it->second];
    auto& map = local[it->second];
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[f][k];
      auto [vit, vnew] = map.emplace(v, static_cast<int>(piece.vertices.size()));
      if (vnew) piece.vertices.push_back(mesh.vertices[v]);
      g[k] = vit->second;
    }
    piece.faces.push_back(g);
  }
  return pieces;
}

MassProperties mass_properties(const TriMesh& mesh) {
  MassProperties mp;
  if (mesh.faces.empty()) return mp;
  // Integrate relative to the bounds centre for accuracy far from the origin.
  const Eigen::Vector3d o = bounds(mesh).center();
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& f : mesh.faces) {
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

double lowest_z(const TriMesh& mesh, const Pose& X) {
  double z = 1e300;
  for (const auto& v : mesh.vertices) z = std::min(z, (X * v).z());
  return z;
}

}  // namespace gengrasp::sim
