#include "core/hand/mesh_surface.h"

#include "core/common/check.h"
#include "core/geometry/mesh_topology.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace gengrasp {
namespace {

constexpr int kLeafSize = 4;
constexpr int kMaxStack = 128;

double box_distance_squared(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                            const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

// Interior angle of the triangle at vertex a.
double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

// reference: Ericson, Real-Time Collision Detection (2005), Sec. 5.1.5 (Voronoi regions).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                    TriangleFeature* feature) {
  TriangleFeature f = TriangleFeature::kFace;
  Eigen::Vector3d out;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  if (d1 <= 0.0 && d2 <= 0.0) {
    f = TriangleFeature::kVertexA;
    out = a;
  } else if (d3 >= 0.0 && d4 <= d3) {
    f = TriangleFeature::kVertexB;
    out = b;
  } else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    f = TriangleFeature::kEdgeAB;
    out = a + (d1 / (d1 - d3)) * ab;
  } else if (d6 >= 0.0 && d5 <= d6) {
    f = TriangleFeature::kVertexC;
    out = c;
  } else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    f = TriangleFeature::kEdgeCA;
    out = a + (d2 / (d2 - d6)) * ac;
  } else if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    f = TriangleFeature::kEdgeBC;
    out = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  } else {
    const double denom = 1.0 / (va + vb + vc);
    out = a + ab * (vb * denom) + ac * (vc * denom);
  }
  if (feature) *feature = f;
  return out;
}

MeshSurface::MeshSurface(TriangleMesh mesh, bool distance_grid) : mesh_(std::move(mesh)) {
  const auto& V = mesh_.vertices;
  const auto& T = mesh_.triangles;
  const int nt = static_cast<int>(T.size());
  bounds_ = gengrasp::bounds(mesh_);
  area_ = mesh_area(mesh_);
  closed_ = is_closed(mesh_);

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

  // Hierarchy over triangle centroids.
  std::vector<Eigen::Vector3d> centroids(nt);
  for (int i = 0; i < nt; ++i) centroids[i] = (V[T[i][0]] + V[T[i][1]] + V[T[i][2]]) / 3.0;
  order_.resize(nt);
  for (int i = 0; i < nt; ++i) order_[i] = i;
  nodes_.reserve(2 * static_cast<size_t>(nt / kLeafSize + 1));
  if (nt > 0) {
    nodes_.emplace_back();
    build(0, 0, nt, centroids, 1);
  }
  GENGRASP_CHECK(max_depth_ < kMaxStack, "the mesh hierarchy is deeper than the search stack");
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

void MeshSurface::build(int node, int begin, int end,
                        const std::vector<Eigen::Vector3d>& centroids, int depth) {
  max_depth_ = std::max(max_depth_, depth);
  Eigen::AlignedBox3d box, cbox;
  for (int i = begin; i < end; ++i) {
    const Eigen::Vector3i& t = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.extend(mesh_.vertices[t[k]]);
    cbox.extend(centroids[order_[i]]);
  }
  nodes_[node].lo = box.min();
  nodes_[node].hi = box.max();
  nodes_[node].begin = begin;
  nodes_[node].end = end;
  if (end - begin <= kLeafSize) return;
  int axis = 0;
  cbox.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
  const int child = static_cast<int>(nodes_.size());
  nodes_[node].child = child;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(child, begin, mid, centroids, depth + 1);
  build(child + 1, mid, end, centroids, depth + 1);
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
  if (nodes_.empty()) return 0.0;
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
  if (nodes_.empty()) return out;
  double best_d2 = std::numeric_limits<double>::infinity();
  int best_tri = -1;
  TriangleFeature best_feature = TriangleFeature::kFace;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  if (seed >= 0) {
    const Eigen::Vector3i& t = mesh_.triangles[seed];
    best_point = closest_on_triangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]],
                                     mesh_.vertices[t[2]], &best_feature);
    best_d2 = (p - best_point).squaredNorm();
    best_tri = seed;
  }

  // Depth-first, nearer child first, pruning boxes farther than the best so far.
  int stack[kMaxStack];
  double stack_d2[kMaxStack];
  int top = 0;
  stack[top] = 0;
  stack_d2[top++] = box_distance_squared(nodes_[0].lo, nodes_[0].hi, p);
  while (top > 0) {
    --top;
    if (stack_d2[top] > best_d2) continue;  // ties explored: the lowest index wins
    const Node& node = nodes_[stack[top]];
    if (node.child < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const int ti = order_[i];
        const Eigen::Vector3i& t = mesh_.triangles[ti];
        TriangleFeature f;
        const Eigen::Vector3d q =
            closest_on_triangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], &f);
        const double d2 = (p - q).squaredNorm();
        if (d2 < best_d2 || (d2 == best_d2 && ti < best_tri)) {
          best_d2 = d2;
          best_tri = ti;
          best_feature = f;
          best_point = q;
        }
      }
      continue;
    }
    const Node& l = nodes_[node.child];
    const Node& r = nodes_[node.child + 1];
    const double dl = box_distance_squared(l.lo, l.hi, p);
    const double dr = box_distance_squared(r.lo, r.hi, p);
    GENGRASP_CHECK(top + 2 <= kMaxStack, "search stack overflow");
    // Push the farther first so the nearer is visited next.
    if (dl <= dr) {
      stack[top] = node.child + 1;
      stack_d2[top++] = dr;
      stack[top] = node.child;
      stack_d2[top++] = dl;
    } else {
      stack[top] = node.child;
      stack_d2[top++] = dl;
      stack[top] = node.child + 1;
      stack_d2[top++] = dr;
    }
  }
  assert(best_tri >= 0);

  const Eigen::Vector3i& t = mesh_.triangles[best_tri];
  Eigen::Vector3d pseudo = face_normals_[best_tri];
  switch (best_feature) {
    case TriangleFeature::kFace: break;
    case TriangleFeature::kVertexA: pseudo = vertex_normals_[t[0]]; break;
    case TriangleFeature::kVertexB: pseudo = vertex_normals_[t[1]]; break;
    case TriangleFeature::kVertexC: pseudo = vertex_normals_[t[2]]; break;
    case TriangleFeature::kEdgeAB: pseudo = edge_normals_[3 * best_tri + 0]; break;
    case TriangleFeature::kEdgeBC: pseudo = edge_normals_[3 * best_tri + 1]; break;
    case TriangleFeature::kEdgeCA: pseudo = edge_normals_[3 * best_tri + 2]; break;
  }
  const Eigen::Vector3d d = p - best_point;
  const double dist = std::sqrt(best_d2);
  const double sign = d.dot(pseudo) < 0.0 ? -1.0 : 1.0;
  out.p = best_point;
  out.signed_distance = sign * dist;
  out.n = dist > 1e-300 ? Eigen::Vector3d(sign * d / dist) : face_normals_[best_tri];
  if (triangle) *triangle = best_tri;
  return out;
}

}  // namespace gengrasp
