#include "core/hand/mesh_surface.h"

#include "core/common/check.h"
#include "core/geometry/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace gengrasp {
namespace {

// Interior angle of the triangle at vertex a.
double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

MeshSurface::MeshSurface(TriangleMesh mesh, bool distance_grid) : bvh_(std::move(mesh)) {
  const TriangleMesh& m = bvh_.mesh();
  const auto& V = m.vertices;
  const auto& T = m.triangles;
  const int nt = static_cast<int>(T.size());
  bounds_ = gengrasp::bounds(m);
  area_ = mesh_area(m);
  closed_ = is_closed(m);

  // Face, edge and vertex pseudo-normals.
  face_normals_.resize(nt);
  vertex_normals_.assign(V.size(), Eigen::Vector3d::Zero());
  std::unordered_map<std::uint64_t, Eigen::Vector3d> edge_sum;
  const auto edge_key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  };
  for (int i = 0; i < nt; ++i) {
    const Eigen::Vector3d &a = V[T[i][0]], &b = V[T[i][1]], &c = V[T[i][2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    n = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
    face_normals_[i] = n;
    vertex_normals_[T[i][0]] += angle_at(a, b, c) * n;
    vertex_normals_[T[i][1]] += angle_at(b, c, a) * n;
    vertex_normals_[T[i][2]] += angle_at(c, a, b) * n;
    for (int e = 0; e < 3; ++e) {
      auto [it, inserted] = edge_sum.emplace(edge_key(T[i][e], T[i][(e + 1) % 3]), n);
      if (!inserted) it->second += n;
    }
  }
  for (Eigen::Vector3d& n : vertex_normals_) {
    const double len = n.norm();
    if (len > 0.0) n /= len;
  }
  edge_normals_.resize(3 * static_cast<size_t>(nt));
  for (int i = 0; i < nt; ++i)
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d& s = edge_sum[edge_key(T[i][e], T[i][(e + 1) % 3])];
      const double len = s.norm();
      edge_normals_[3 * i + e] = len > 0.0 ? Eigen::Vector3d(s / len) : face_normals_[i];
    }

  if (distance_grid && nt > 0) build_grid();
}

void MeshSurface::build_grid() {
  constexpr int kMaxNodes = 33;
  const double extent = bounds_.sizes().maxCoeff();
  grid_cell_ = std::max(extent / (kMaxNodes - 3), 1e-6);
  // One cell of margin around the bounds, so the grid covers every point near the mesh.
  grid_origin_ = bounds_.min() - Eigen::Vector3d::Constant(grid_cell_);
  grid_dims_ = ((bounds_.sizes() / grid_cell_).array().ceil() + 3.0).cast<int>().matrix();
  grid_dims_ = grid_dims_.cwiseMin(kMaxNodes);
  const int n = grid_dims_.prod();
  grid_sd_.resize(n);
  grid_triangle_.resize(n);
  int seed = -1;
  for (int k = 0; k < grid_dims_.z(); ++k)
    for (int j = 0; j < grid_dims_.y(); ++j)
      for (int i = 0; i < grid_dims_.x(); ++i) {
        const int index = (k * grid_dims_.y() + j) * grid_dims_.x() + i;
        const Eigen::Vector3d p = grid_origin_ + grid_cell_ * Eigen::Vector3d(i, j, k);
        // The previous node's triangle is a good first guess for this one.
        int tri = -1;
        const SurfacePoint sp = search(p, seed, &tri);
        grid_sd_[index] = static_cast<float>(sp.signed_distance);
        grid_triangle_[index] = tri;
        seed = tri;
      }
}

int MeshSurface::nearest_node(const Eigen::Vector3d& p, bool clamp,
                              Eigen::Vector3d* node_position) const {
  if (grid_sd_.empty()) return -1;
  const Eigen::Vector3d u = (p - grid_origin_) / grid_cell_;
  const Eigen::Array3d top = (grid_dims_.array() - 1).cast<double>();
  Eigen::Array3d r = u.array().round();
  if (clamp) r = r.max(0.0).min(top);
  if ((r < 0.0).any() || (r > top).any()) return -1;
  const Eigen::Vector3i c = r.cast<int>().matrix();
  *node_position = grid_origin_ + grid_cell_ * c.cast<double>();
  return (c.z() * grid_dims_.y() + c.y()) * grid_dims_.x() + c.x();
}

SurfacePoint MeshSurface::closest(const Eigen::Vector3d& p) const {
  // The nearest node's triangle (on the grid's border for far points) starts the search.
  Eigen::Vector3d g;
  const int node = nearest_node(p, true, &g);
  return search(p, node >= 0 ? grid_triangle_[node] : -1, nullptr);
}

double MeshSurface::penetration_depth(const Eigen::Vector3d& p, double known_depth) const {
  if (bvh_.mesh().triangles.empty()) return 0.0;
  if (!grid_sd_.empty() && closed_) {
    Eigen::Vector3d g;
    const int node = nearest_node(p, false, &g);
    // Off the grid means outside the bounds: not inside.
    if (node < 0) return 0.0;
    // 1-Lipschitz: depth(p) lies in [-sd(g) - r, -sd(g) + r], r = |p - g| (plus 1e-7 m for
    // the grid's float rounding).
    const double r = (p - g).norm() + 1e-7;
    const double sd_g = grid_sd_[node];
    if (sd_g > r) return 0.0;                                // surely outside
    if (-sd_g > r && -sd_g + r <= known_depth) return -sd_g - r;  // surely inside, not deeper
    return std::max(0.0, -search(p, grid_triangle_[node], nullptr).signed_distance);
  }
  if (!bounds_.contains(p)) return 0.0;
  return std::max(0.0, -search(p, -1, nullptr).signed_distance);
}

SurfacePoint MeshSurface::search(const Eigen::Vector3d& p, int seed, int* triangle) const {
  SurfacePoint out;
  const TriangleBvh::Closest c = bvh_.closest(p, seed);
  const int best_tri = c.triangle;
  if (best_tri < 0) return out;

  const Eigen::Vector3i& t = bvh_.mesh().triangles[best_tri];
  Eigen::Vector3d pseudo = face_normals_[best_tri];
  switch (c.feature) {
    case TriangleFeature::kFace: break;
    case TriangleFeature::kVertexA: pseudo = vertex_normals_[t[0]]; break;
    case TriangleFeature::kVertexB: pseudo = vertex_normals_[t[1]]; break;
    case TriangleFeature::kVertexC: pseudo = vertex_normals_[t[2]]; break;
    case TriangleFeature::kEdgeAB: pseudo = edge_normals_[3 * best_tri + 0]; break;
    case TriangleFeature::kEdgeBC: pseudo = edge_normals_[3 * best_tri + 1]; break;
    case TriangleFeature::kEdgeCA: pseudo = edge_normals_[3 * best_tri + 2]; break;
  }
  const Eigen::Vector3d d = p - c.point;
  const double dist = std::sqrt(c.distance_squared);
  const double sign = d.dot(pseudo) < 0.0 ? -1.0 : 1.0;
  out.p = c.point;
  out.signed_distance = sign * dist;
  out.n = dist > 1e-300 ? Eigen::Vector3d(sign * d / dist) : face_normals_[best_tri];
  if (triangle) *triangle = best_tri;
  return out;
}

}  // namespace gengrasp
