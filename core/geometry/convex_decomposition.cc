#include "core/geometry/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <tuple>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/triangle_bvh.h"

namespace gengrasp {
namespace {

struct Grid {
  Eigen::Vector3d origin;
  double h = 0;
  int n[3] = {1, 1, 1};
  int index(int i, int j, int k) const { return (k * n[1] + j) * n[0] + i; }
  int size() const { return n[0] * n[1] * n[2]; }
  Eigen::Vector3d corner(int i, int j, int k) const {
    return origin + h * Eigen::Vector3d(i, j, k);
  }
};

constexpr char kInterior = 1;  // voxel centre inside, surface not touching
constexpr char kSurface = 2;   // the surface passes through the voxel

// Occupied voxels: centre inside (column parity) or touched by the surface.
std::vector<char> voxelise(const TriangleBvh& bvh, const Grid& g) {
  std::vector<char> occ(g.size(), 0);
  std::vector<double> ts;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      // A tiny offset keeps the column off mesh edges lying on grid lines.
      const Eigen::Vector3d o = g.corner(i, j, 0) + g.h * Eigen::Vector3d(0.5 + 1.37e-5, 0.5 + 2.91e-5, -1.0);
      bvh.all_hits(o, Eigen::Vector3d::UnitZ(), &ts);
      const bool reliable = ts.size() % 2 == 0;
      for (int k = 0; k < g.n[2]; ++k) {
        const double t = g.h * (k + 1.5);  // centre of voxel k along the column
        bool inside;
        if (reliable)
          inside = (std::lower_bound(ts.begin(), ts.end(), t) - ts.begin()) % 2 == 1;
        else
          inside = bvh.contains(g.corner(i, j, k) + Eigen::Vector3d::Constant(0.5 * g.h));
        if (inside) occ[g.index(i, j, k)] = kInterior;
      }
    }
  const TriangleMesh& m = bvh.mesh();
  for (const auto& f : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[f[0]];
    const Eigen::Vector3d& b = m.vertices[f[1]];
    const Eigen::Vector3d& c = m.vertices[f[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int s = std::max(1, static_cast<int>(std::ceil(longest / (0.5 * g.h))));
    for (int u = 0; u <= s; ++u)
      for (int v = 0; u + v <= s; ++v) {
        const Eigen::Vector3d p = a + (b - a) * (double(u) / s) + (c - a) * (double(v) / s);
        int idx[3];
        for (int d = 0; d < 3; ++d)
          idx[d] = std::clamp(static_cast<int>(std::floor((p[d] - g.origin[d]) / g.h)), 0, g.n[d] - 1);
        occ[g.index(idx[0], idx[1], idx[2])] = kSurface;
      }
  }
  return occ;
}

// Inside intervals [z0, z1] of vertical sub-columns, `sub` per voxel along x
// and y: the solid's volume in any box of voxels, from ray parity.
class SolidColumns {
 public:
  SolidColumns(const TriangleBvh& bvh, const Grid& g, int sub) : g_(g), sub_(sub) {
    nx_ = g.n[0] * sub, ny_ = g.n[1] * sub;
    intervals_.resize(static_cast<size_t>(nx_) * ny_);
    std::vector<double> ts;
    const double z_start = g.origin.z() - g.h;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector3d o(g.origin.x() + g.h * (i + 0.5 + 1.37e-5) / sub,
                                g.origin.y() + g.h * (j + 0.5 + 2.91e-5) / sub, z_start);
        bvh.all_hits(o, Eigen::Vector3d::UnitZ(), &ts);
        if (ts.size() % 2 != 0) ts.pop_back();  // a grazing hit: drop the unmatched exit
        auto& iv = intervals_[static_cast<size_t>(j) * nx_ + i];
        for (size_t k = 0; k + 1 < ts.size(); k += 2) iv.emplace_back(z_start + ts[k], z_start + ts[k + 1]);
      }
  }
  // Volume of the solid inside a box of voxels (inclusive index ranges).
  double volume(const int lo[3], const int hi[3]) const {
    const double z0 = g_.origin.z() + g_.h * lo[2], z1 = g_.origin.z() + g_.h * (hi[2] + 1);
    double length = 0;
    for (int j = lo[1] * sub_; j < (hi[1] + 1) * sub_; ++j)
      for (int i = lo[0] * sub_; i < (hi[0] + 1) * sub_; ++i)
        for (const auto& [a, b] : intervals_[static_cast<size_t>(j) * nx_ + i])
          length += std::max(0.0, std::min(b, z1) - std::max(a, z0));
    return length * (g_.h / sub_) * (g_.h / sub_);
  }

 private:
  const Grid& g_;
  int sub_, nx_, ny_;
  std::vector<std::vector<std::pair<double, double>>> intervals_;
};

struct Box {
  int lo[3], hi[3];  // inclusive voxel ranges
};

// Greedy cover of the occupied voxels by boxes; label[v] = box index or -1.
// A box holds voxels of one kind, that of its first voxel: interior boxes
// grow freely (their pieces are exact boxes), surface boxes at most
// `max_side` voxels a side (their pieces follow the surface).
std::vector<Box> greedy_boxes(const Grid& g, const std::vector<char>& occ, int max_side,
                              std::vector<int>* label) {
  label->assign(g.size(), -1);
  std::vector<Box> boxes;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const char kind = occ[g.index(i, j, k)];
        if (!kind || (*label)[g.index(i, j, k)] >= 0) continue;
        const int cap = kind == kSurface ? max_side : 1 << 30;
        auto free_at = [&](int x, int y, int z) {
          const int v = g.index(x, y, z);
          return occ[v] == kind && (*label)[v] < 0;
        };
        Box b{{i, j, k}, {i, j, k}};
        while (b.hi[0] + 1 < g.n[0] && b.hi[0] + 1 - i < cap && free_at(b.hi[0] + 1, j, k)) ++b.hi[0];
        for (bool grow = true; grow && b.hi[1] + 1 < g.n[1] && b.hi[1] + 1 - j < cap;) {
          for (int x = b.lo[0]; x <= b.hi[0] && grow; ++x) grow = free_at(x, b.hi[1] + 1, k);
          if (grow) ++b.hi[1];
        }
        for (bool grow = true; grow && b.hi[2] + 1 < g.n[2] && b.hi[2] + 1 - k < cap;) {
          for (int y = b.lo[1]; y <= b.hi[1] && grow; ++y)
            for (int x = b.lo[0]; x <= b.hi[0] && grow; ++x) grow = free_at(x, y, b.hi[2] + 1);
          if (grow) ++b.hi[2];
        }
        const int id = static_cast<int>(boxes.size());
        for (int z = b.lo[2]; z <= b.hi[2]; ++z)
          for (int y = b.lo[1]; y <= b.hi[1]; ++y)
            for (int x = b.lo[0]; x <= b.hi[0]; ++x) (*label)[g.index(x, y, z)] = id;
        boxes.push_back(b);
      }
  return boxes;
}

// Sutherland-Hodgman clipping of a polygon to lo <= p[axis] (sign +1) or p[axis] <= hi (sign -1).
void clip(std::vector<Eigen::Vector3d>& poly, int axis, double bound, double sign) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& a = poly[i];
    const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      Eigen::Vector3d p = a + t * (b - a);
      p[axis] = bound;
      out.push_back(p);
    }
  }
  poly.swap(out);
}

// Points whose hull is conv(solid ∩ box): clipped surface plus inside corners.
std::vector<Eigen::Vector3d> solid_in_box(const TriangleBvh& bvh, const Eigen::AlignedBox3d& box) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> triangles;
  bvh.triangles_overlapping(box, &triangles);
  const TriangleMesh& m = bvh.mesh();
  std::vector<Eigen::Vector3d> poly;
  for (int f : triangles) {
    poly = {m.vertices[m.triangles[f][0]], m.vertices[m.triangles[f][1]], m.vertices[m.triangles[f][2]]};
    for (int a = 0; a < 3 && !poly.empty(); ++a) {
      clip(poly, a, box.min()[a], 1.0);
      if (!poly.empty()) clip(poly, a, box.max()[a], -1.0);
    }
    pts.insert(pts.end(), poly.begin(), poly.end());
  }
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? box.max().x() : box.min().x(), (c & 2) ? box.max().y() : box.min().y(),
                            (c & 4) ? box.max().z() : box.min().z());
    if (bvh.contains(p)) pts.push_back(p);
  }
  return pts;
}

// Unit directions, the vertices of a twice subdivided icosahedron (162).
const std::vector<Eigen::Vector3d>& support_directions() {
  static const std::vector<Eigen::Vector3d> dirs = [] {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& p : v) p.normalize();
    for (int level = 0; level < 2; ++level) {
      std::map<std::pair<int, int>, int> mid;
      auto midpoint = [&](int a, int b) {
        auto [it, fresh] = mid.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(v.size()));
        if (fresh) v.push_back((v[a] + v[b]).normalized());
        return it->second;
      };
      std::vector<Eigen::Vector3i> g;
      for (const auto& F : f) {
        const int a = midpoint(F[0], F[1]), b = midpoint(F[1], F[2]), c = midpoint(F[2], F[0]);
        g.insert(g.end(), {{F[0], a, c}, {F[1], b, a}, {F[2], c, b}, {a, b, c}});
      }
      f.swap(g);
    }
    return v;
  }();
  return dirs;
}

// The points extreme along the support directions: a polytope inscribed in
// the hull with at most 162 vertices, within about 1% of the hull's size on
// smooth parts and exact at sharp corners. Keeps merged hulls cheap.
std::vector<Eigen::Vector3d> support_points(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() <= support_directions().size()) return pts;
  std::vector<int> chosen;
  for (const auto& d : support_directions()) {
    int best = 0;
    double best_dot = -1e300;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double x = d.dot(pts[i]);
      if (x > best_dot) best_dot = x, best = static_cast<int>(i);
    }
    chosen.push_back(best);
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  std::vector<Eigen::Vector3d> out;
  for (int i : chosen) out.push_back(pts[i]);
  return out;
}

struct Piece {
  std::vector<Eigen::Vector3d> hull_points;
  double solid = 0;  // volume of the solid in the piece's boxes
  std::set<int> neighbours;
  int version = 0;
  bool alive = true;
};

struct Candidate {
  double cost;  // the fraction of the merged hull that is not the pieces' solid
  int a, b, va, vb;
  std::vector<Eigen::Vector3d> hull_points;
  bool operator>(const Candidate& o) const { return std::tie(cost, a, b) > std::tie(o.cost, o.a, o.b); }
};

// Lazy greedy merging, cheapest first. A pair's cost is the empty fraction of
// its merged hull: 1 - (solid of the two pieces) / (hull volume); solid of
// other pieces inside the hull counts as empty, so hulls do not grow over
// their neighbours.
// After a merge the new piece's pairs are queued with the merge's cost (a near
// lower bound: bigger pieces are rarely more convex) and only evaluated when
// they reach the front of the queue.
class Merger {
 public:
  explicit Merger(std::vector<Piece>& pieces) : pieces_(pieces) {}

  void run(const DecompositionParams& params) {
    for (int a = 0; a < static_cast<int>(pieces_.size()); ++a)
      for (int b : pieces_[a].neighbours)
        if (a < b) queue_.push(evaluate(a, b));
    int alive = 0;
    for (const Piece& p : pieces_) alive += p.alive;
    while (!queue_.empty()) {
      Candidate c = queue_.top();
      queue_.pop();
      Piece& A = pieces_[c.a];
      Piece& B = pieces_[c.b];
      if (!A.alive || !B.alive || !A.neighbours.count(c.b)) continue;
      if (A.version != c.va || B.version != c.vb) {
        if (evaluated_.insert({c.a, c.b, A.version, B.version}).second) queue_.push(evaluate(c.a, c.b));
        continue;
      }
      if (c.cost > params.concavity && alive <= params.max_pieces) break;
      join(c);
      --alive;
    }
  }

 private:
  Candidate evaluate(int a, int b) {
    if (a > b) std::swap(a, b);
    std::vector<Eigen::Vector3d> pts = pieces_[a].hull_points;
    pts.insert(pts.end(), pieces_[b].hull_points.begin(), pieces_[b].hull_points.end());
    const TriangleMesh hull = convex_hull(pts);
    const double hull_volume = hull.empty() ? 0.0 : mass_properties(hull).volume;
    const double solid = pieces_[a].solid + pieces_[b].solid;
    const double cost = hull_volume > 0 ? std::max(0.0, 1.0 - solid / hull_volume) : 1.0;
    return {cost, a, b, pieces_[a].version, pieces_[b].version, support_points(hull.vertices)};
  }

  void join(Candidate& c) {  // B joins A
    Piece& A = pieces_[c.a];
    Piece& B = pieces_[c.b];
    A.hull_points = std::move(c.hull_points);
    A.solid += B.solid;
    ++A.version;
    B.alive = false;
    for (int k : B.neighbours) {
      if (k == c.a) continue;
      pieces_[k].neighbours.erase(c.b);
      pieces_[k].neighbours.insert(c.a);
      A.neighbours.insert(k);
    }
    A.neighbours.erase(c.b);
    B.neighbours.clear();
    for (int k : A.neighbours) queue_.push({std::max(c.cost, 0.0), std::min(c.a, k), std::max(c.a, k), -1, -1, {}});
  }

  std::vector<Piece>& pieces_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue_;
  std::set<std::tuple<int, int, int, int>> evaluated_;  // (a, b, version a, version b)
};

}  // namespace

std::vector<TriangleMesh> convex_decomposition(const TriangleMesh& mesh, const std::string& name,
                                          const DecompositionParams& params) {
  const EdgeReport edges = check_edges(mesh);
  if (!edges.nearly_watertight())
    throw InputError(name, "mesh is not watertight (" + std::to_string(edges.boundary_edges) +
                               " open edges, " + std::to_string(edges.nonmanifold_edges) +
                               " non-manifold, " + std::to_string(edges.misoriented_edges) +
                               " misoriented); give convex pieces as its collision mesh");
  const Eigen::AlignedBox3d b = bounds(mesh);
  Grid g;
  g.h = b.sizes().maxCoeff() / std::max(1, params.resolution);
  if (!(g.h > 0)) throw InputError(name, "mesh has no extent");
  for (int d = 0; d < 3; ++d) g.n[d] = std::max(1, static_cast<int>(std::ceil(b.sizes()[d] / g.h - 1e-9)));
  g.origin = b.center() - 0.5 * g.h * Eigen::Vector3d(g.n[0], g.n[1], g.n[2]);

  // A (nearly) convex solid is its own hull.
  const TriangleMesh hull = convex_hull(mesh.vertices);
  const double solid_volume = std::abs(mass_properties(mesh).volume);
  if (!hull.empty() && solid_volume >= (1.0 - params.convex_tolerance) * mass_properties(hull).volume)
    return {convex_hull(support_points(hull.vertices))};

  const TriangleBvh bvh(mesh);
  const std::vector<char> occ = voxelise(bvh, g);
  std::vector<int> label;
  const std::vector<Box> boxes = greedy_boxes(g, occ, params.max_box, &label);
  const SolidColumns columns(bvh, g, 3);

  // One piece per box with a solid part; empty slivers are dropped.
  std::vector<Piece> pieces(boxes.size());
  const double min_volume = 1e-3 * g.h * g.h * g.h;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::AlignedBox3d box(g.corner(boxes[i].lo[0], boxes[i].lo[1], boxes[i].lo[2]),
                                  g.corner(boxes[i].hi[0] + 1, boxes[i].hi[1] + 1, boxes[i].hi[2] + 1));
    const TriangleMesh hull = convex_hull(solid_in_box(bvh, box));
    const double vol = hull.empty() ? 0.0 : mass_properties(hull).volume;
    if (vol < min_volume) {
      pieces[i].alive = false;
      continue;
    }
    pieces[i].hull_points = support_points(hull.vertices);
    pieces[i].solid = columns.volume(boxes[i].lo, boxes[i].hi);
  }
  // Neighbours: boxes sharing a voxel face.
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const int a = label[g.index(i, j, k)];
        if (a < 0 || !pieces[a].alive) continue;
        const int nb[3] = {i + 1 < g.n[0] ? label[g.index(i + 1, j, k)] : -1,
                           j + 1 < g.n[1] ? label[g.index(i, j + 1, k)] : -1,
                           k + 1 < g.n[2] ? label[g.index(i, j, k + 1)] : -1};
        for (int c : nb)
          if (c >= 0 && c != a && pieces[c].alive) {
            pieces[a].neighbours.insert(c);
            pieces[c].neighbours.insert(a);
          }
      }
  Merger(pieces).run(params);

  std::vector<TriangleMesh> out;
  for (const Piece& p : pieces)
    if (p.alive) out.push_back(convex_hull(p.hull_points));
  if (out.empty()) throw InputError(name, "convex decomposition found no solid (is the mesh closed?)");
  return out;
}

}  // namespace gengrasp
