#include "core/geometry/triangle_bvh.h"

#include "core/common/check.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gengrasp {
namespace {

constexpr int kLeafSize = 4;
// Traversal stacks hold at most one pending sibling per level (plus the node in hand).
constexpr int kMaxStack = 128;

// Moller-Trumbore ray/triangle test; returns t or a negative value.
inline double ray_triangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                           const Eigen::Vector3d& v0, const Eigen::Vector3d& e1,
                           const Eigen::Vector3d& e2) {
  const Eigen::Vector3d pvec = d.cross(e2);
  const double det = e1.dot(pvec);
  if (std::abs(det) < 1e-300) return -1.0;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tvec = o - v0;
  const double u = tvec.dot(pvec) * inv;
  if (u < 0.0 || u > 1.0) return -1.0;
  const Eigen::Vector3d qvec = tvec.cross(e1);
  const double v = d.dot(qvec) * inv;
  if (v < 0.0 || u + v > 1.0) return -1.0;
  return e2.dot(qvec) * inv;
}

// Slab test; entry distance or +inf when the box is missed within [0, t_max].
inline double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& inv_d, const Eigen::Vector3d& lo,
                      const Eigen::Vector3d& hi, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    double ta = (lo[a] - o[a]) * inv_d[a];
    double tb = (hi[a] - o[a]) * inv_d[a];
    if (ta > tb) std::swap(ta, tb);
    if (std::isnan(ta) || std::isnan(tb)) {  // ray parallel to the slab and on its boundary
      if (o[a] < lo[a] || o[a] > hi[a]) return INFINITY;
      continue;
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return INFINITY;
  }
  return t0;
}

// Squared distance from p to the box [lo, hi] (0 inside).
inline double box_distance_squared(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace

TriangleBvh::TriangleBvh(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  const int n = static_cast<int>(mesh_.triangles.size());
  tris_.resize(n);
  std::vector<Eigen::Vector3d> centroids(n);
  for (int i = 0; i < n; ++i) {
    const auto& f = mesh_.triangles[i];
    const Eigen::Vector3d& a = mesh_.vertices[f[0]];
    tris_[i].v0 = a;
    tris_[i].e1 = mesh_.vertices[f[1]] - a;
    tris_[i].e2 = mesh_.vertices[f[2]] - a;
    centroids[i] = (a + mesh_.vertices[f[1]] + mesh_.vertices[f[2]]) / 3.0;
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * n / kLeafSize + 2);
  if (n > 0) build(0, n, centroids, 1);
}

int TriangleBvh::build(int begin, int end, std::vector<Eigen::Vector3d>& centroids, int depth) {
  // Median splits halve the count: the depth is about log2(n / 4), far below the stack.
  GENGRASP_CHECK(depth + 2 < kMaxStack, "the mesh hierarchy is deeper than the search stack");
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, cbox;
  for (int i = begin; i < end; ++i) {
    const auto& f = mesh_.triangles[order_[i]];
    for (int k = 0; k < 3; ++k) box.extend(mesh_.vertices[f[k]]);
    cbox.extend(centroids[order_[i]]);
  }
  nodes_[index].lo = box.min();
  nodes_[index].hi = box.max();
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  const Eigen::Vector3d ext = cbox.sizes();
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) {
                     if (centroids[a][axis] != centroids[b][axis])
                       return centroids[a][axis] < centroids[b][axis];
                     return a < b;
                   });
  const int left = build(begin, mid, centroids, depth + 1);
  const int right = build(mid, end, centroids, depth + 1);
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_[index].right = right;
  return index;
}

template <typename Visit>
void TriangleBvh::traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                           Visit&& visit) const {
  if (nodes_.empty()) return;
  const Eigen::Vector3d inv_d = dir.cwiseInverse();
  int stack[kMaxStack];
  int top = 0;
  stack[top++] = 0;
  double limit = t_max;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (ray_box(origin, inv_d, node.lo, node.hi, limit) == INFINITY) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Tri& t = tris_[order_[i]];
        const double hit = ray_triangle(origin, dir, t.v0, t.e1, t.e2);
        if (hit > 0.0 && hit < limit) limit = visit(order_[i], hit, limit);
      }
    } else {
      // Visit the nearer child first.
      const Node& l = nodes_[node.first];
      const Node& r = nodes_[node.right];
      const double tl = ray_box(origin, inv_d, l.lo, l.hi, limit);
      const double tr = ray_box(origin, inv_d, r.lo, r.hi, limit);
      if (tl <= tr) {
        if (tr != INFINITY) stack[top++] = node.right;
        if (tl != INFINITY) stack[top++] = node.first;
      } else {
        if (tl != INFINITY) stack[top++] = node.first;
        stack[top++] = node.right;
      }
    }
  }
}

bool TriangleBvh::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                            Hit* hit) const {
  int best = -1;
  double best_t = t_max;
  traverse(origin, dir, t_max, [&](int triangle, double t, double) {
    best = triangle;
    best_t = t;
    return t;  // shrink the search to nearer hits
  });
  if (best < 0) return false;
  if (hit != nullptr) {
    hit->t = best_t;
    hit->triangle = best;
    const Tri& t = tris_[best];
    hit->normal = t.e1.cross(t.e2).normalized();
  }
  return true;
}

void TriangleBvh::all_hits(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                           std::vector<double>* ts) const {
  ts->clear();
  traverse(origin, dir, INFINITY, [&](int, double t, double limit) {
    ts->push_back(t);
    return limit;
  });
  std::sort(ts->begin(), ts->end());
}

bool TriangleBvh::contains(const Eigen::Vector3d& p) const {
  static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
                                          Eigen::Vector3d(-0.6123, 0.3481, -0.7101).normalized(),
                                          Eigen::Vector3d(0.2017, -0.9123, 0.3561).normalized()};
  int votes = 0;
  std::vector<double> ts;
  for (const auto& d : dirs) {
    all_hits(p, d, &ts);
    votes += static_cast<int>(ts.size() % 2);
  }
  return votes >= 2;
}

TriangleBvh::Closest TriangleBvh::closest(const Eigen::Vector3d& p, int seed) const {
  Closest best;
  if (nodes_.empty()) return best;
  const auto& V = mesh_.vertices;
  const auto consider = [&](int ti) {
    const Eigen::Vector3i& t = mesh_.triangles[ti];
    TriangleFeature f;
    const Eigen::Vector3d q = closest_on_triangle(p, V[t[0]], V[t[1]], V[t[2]], &f);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best.distance_squared || (d2 == best.distance_squared && ti < best.triangle)) {
      best.distance_squared = d2;
      best.triangle = ti;
      best.feature = f;
      best.point = q;
    }
  };
  if (seed >= 0 && seed < static_cast<int>(mesh_.triangles.size())) consider(seed);

  // Depth-first, nearer child first, pruning boxes farther than the best so far (boxes at the
  // same distance are explored: the lowest index must win).
  int stack[kMaxStack];
  double stack_d2[kMaxStack];
  int top = 0;
  stack[top] = 0;
  stack_d2[top++] = box_distance_squared(nodes_[0].lo, nodes_[0].hi, p);
  while (top > 0) {
    --top;
    if (stack_d2[top] > best.distance_squared) continue;
    const Node& node = nodes_[stack[top]];
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) consider(order_[i]);
      continue;
    }
    const Node& l = nodes_[node.first];
    const Node& r = nodes_[node.right];
    const double dl = box_distance_squared(l.lo, l.hi, p);
    const double dr = box_distance_squared(r.lo, r.hi, p);
    GENGRASP_CHECK(top + 2 <= kMaxStack, "closest-point search stack overflow");
    // Push the farther first so the nearer is visited next.
    const bool left_nearer = dl <= dr;
    stack[top] = left_nearer ? node.right : node.first;
    stack_d2[top++] = left_nearer ? dr : dl;
    stack[top] = left_nearer ? node.first : node.right;
    stack_d2[top++] = left_nearer ? dl : dr;
  }
  return best;
}

void TriangleBvh::triangles_overlapping(const Eigen::AlignedBox3d& box, std::vector<int>* triangles) const {
  triangles->clear();
  if (nodes_.empty()) return;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if ((node.hi.array() < box.min().array()).any() || (node.lo.array() > box.max().array()).any()) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const auto& f = mesh_.triangles[order_[i]];
        Eigen::AlignedBox3d triangle_box;
        for (int k = 0; k < 3; ++k) triangle_box.extend(mesh_.vertices[f[k]]);
        if (triangle_box.intersects(box)) triangles->push_back(order_[i]);
      }
    } else {
      stack.push_back(node.right);
      stack.push_back(node.first);
    }
  }
  std::sort(triangles->begin(), triangles->end());
}

}  // namespace gengrasp
