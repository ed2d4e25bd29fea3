#include "core/geometry/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "core/geometry/mass_properties.h"

namespace gengrasp {
namespace {

struct Face {
  int v[3];
  Eigen::Vector3d n;  // unit outward normal
  double d;           // plane: n . x = d
  bool alive = true;
};

Face make_face(const std::vector<Eigen::Vector3d>& p, int a, int b, int c) {
  Face f;
  f.v[0] = a;
  f.v[1] = b;
  f.v[2] = c;
  Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
  const double len = n.norm();
  f.n = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  f.d = f.n.dot(p[a]);
  return f;
}

long long edge_key(int a, int b) { return (static_cast<long long>(a) << 32) | static_cast<unsigned>(b); }

// Indices of four points spanning a tetrahedron, or false when degenerate.
bool initial_simplex(const std::vector<Eigen::Vector3d>& p, double eps, int out[4]) {
  const int n = static_cast<int>(p.size());
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (p[i].x() < p[i0].x()) i0 = i;
  int i1 = -1;
  double best = eps;
  for (int i = 0; i < n; ++i) {
    const double d = (p[i] - p[i0]).norm();
    if (d > best) best = d, i1 = i;
  }
  if (i1 < 0) return false;
  const Eigen::Vector3d u = (p[i1] - p[i0]).normalized();
  int i2 = -1;
  best = eps;
  for (int i = 0; i < n; ++i) {
    const double d = (p[i] - p[i0]).cross(u).norm();
    if (d > best) best = d, i2 = i;
  }
  if (i2 < 0) return false;
  const Eigen::Vector3d nrm = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  int i3 = -1;
  best = eps;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(nrm.dot(p[i] - p[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (i3 < 0) return false;
  out[0] = i0, out[1] = i1, out[2] = i2, out[3] = i3;
  return true;
}

}  // namespace

TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return {};
  const Eigen::AlignedBox3d b = bounds(points);
  const double eps = 1e-9 * std::max(b.sizes().norm(), 1e-12);
  int s[4];
  if (!initial_simplex(points, eps * 10, s)) return {};

  std::vector<Face> faces;
  const Eigen::Vector3d inside = 0.25 * (points[s[0]] + points[s[1]] + points[s[2]] + points[s[3]]);
  const int tri[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
  for (const auto& t : tri) {
    Face f = make_face(points, s[t[0]], s[t[1]], s[t[2]]);
    if (f.n.dot(inside) > f.d) f = make_face(points, s[t[0]], s[t[2]], s[t[1]]);
    faces.push_back(f);
  }

  // Farthest points from the simplex's centre first: fewer faces are made and removed.
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> dist(points.size());
  for (size_t i = 0; i < points.size(); ++i) dist[i] = (points[i] - inside).squaredNorm();
  std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return dist[a] > dist[c]; });

  std::vector<int> visible;
  std::unordered_set<long long> visible_edges;
  std::vector<std::pair<int, int>> horizon;
  std::unordered_map<long long, int> edge_face;
  std::vector<int> joined;
  for (int pi : order) {
    if (pi == s[0] || pi == s[1] || pi == s[2] || pi == s[3]) continue;
    const Eigen::Vector3d& p = points[pi];
    visible.clear();
    int most = -1;
    double most_height = eps;
    for (size_t f = 0; f < faces.size(); ++f) {
      if (!faces[f].alive) continue;
      const double h = faces[f].n.dot(p) - faces[f].d;
      if (h > eps) visible.push_back(static_cast<int>(f));
      if (h > most_height) most_height = h, most = static_cast<int>(f);
    }
    if (visible.empty()) continue;
    // Only the visible faces joined to the most visible one: rounding on nearly flat faces can mark
    // a face elsewhere visible too, and a cap in pieces has a horizon that is not one loop (the
    // faces then multiply without end: a noisy patch of a depth view exhausted memory).
    edge_face.clear();
    for (int f : visible)
      for (int k = 0; k < 3; ++k) edge_face[edge_key(faces[f].v[k], faces[f].v[(k + 1) % 3])] = f;
    joined.assign(1, most);
    faces[most].alive = false;  // marks it taken; every face of the cap is removed below anyway
    for (size_t i = 0; i < joined.size(); ++i) {
      const Face& f = faces[joined[i]];
      for (int k = 0; k < 3; ++k) {
        const auto it = edge_face.find(edge_key(f.v[(k + 1) % 3], f.v[k]));
        if (it != edge_face.end() && faces[it->second].alive) {
          faces[it->second].alive = false;
          joined.push_back(it->second);
        }
      }
    }
    // In their first order (the hull of a connected cap comes out as before).
    visible.erase(std::remove_if(visible.begin(), visible.end(), [&](int f) { return faces[f].alive; }), visible.end());
    visible_edges.clear();
    for (int f : visible)
      for (int k = 0; k < 3; ++k) visible_edges.insert(edge_key(faces[f].v[k], faces[f].v[(k + 1) % 3]));
    horizon.clear();
    for (int f : visible) {
      for (int k = 0; k < 3; ++k) {
        const int a = faces[f].v[k], c = faces[f].v[(k + 1) % 3];
        if (!visible_edges.count(edge_key(c, a))) horizon.emplace_back(a, c);
      }
      faces[f].alive = false;
    }
    for (const auto& [a, c] : horizon) faces.push_back(make_face(points, a, c, pi));
    // Compact now and then so the scan stays proportional to the hull's size.
    if (faces.size() > 64 && faces.size() > 4 * visible.size() + 64) {
      size_t alive = 0;
      for (const auto& f : faces) alive += f.alive;
      if (alive > 2 * points.size() + 8) return {};  // more faces than a hull has: numerically broken
      if (alive * 2 < faces.size())
        faces.erase(std::remove_if(faces.begin(), faces.end(), [](const Face& f) { return !f.alive; }),
                    faces.end());
    }
  }

  TriangleMesh hull;
  std::unordered_map<int, int> remap;
  for (const auto& f : faces) {
    if (!f.alive) continue;
    Eigen::Vector3i g;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = remap.emplace(f.v[k], static_cast<int>(hull.vertices.size()));
      if (inserted) hull.vertices.push_back(points[f.v[k]]);
      g[k] = it->second;
    }
    hull.triangles.push_back(g);
  }
  return hull;
}

double hull_volume(const std::vector<Eigen::Vector3d>& points) {
  const TriangleMesh hull = convex_hull(points);
  return hull.empty() ? 0.0 : std::max(0.0, mass_properties(hull).volume);
}

}  // namespace gengrasp
