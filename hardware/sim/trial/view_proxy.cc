#include "hardware/sim/trial/view_proxy.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/inference/unseen_side.h"

namespace gengrasp::sim {
namespace {

constexpr double kTableGap = 0.0005;  // m: pieces stop this far above the table top

using CellKey = std::tuple<long, long, long>;

// The surface points and their copies behind it, cut into cubes: one convex
// piece per cube (with the points within `overlap` of it), largest first.
std::vector<TriangleMesh> surface_pieces(const std::vector<Eigen::Vector3d>& front,
                                    const std::vector<Eigen::Vector3d>& behind, const ViewProxyParams& p) {
  std::map<CellKey, std::vector<int>> cells;
  for (int i = 0; i < static_cast<int>(front.size()); ++i) {
    const Eigen::Vector3d& x = front[static_cast<size_t>(i)];
    // Every cube within `overlap` of the point takes it, so neighbouring pieces meet.
    long lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = static_cast<long>(std::floor((x[k] - p.overlap) / p.cell));
      hi[k] = static_cast<long>(std::floor((x[k] + p.overlap) / p.cell));
    }
    for (long a = lo[0]; a <= hi[0]; ++a)
      for (long b = lo[1]; b <= hi[1]; ++b)
        for (long c = lo[2]; c <= hi[2]; ++c) cells[{a, b, c}].push_back(i);
  }
  std::vector<std::pair<int, const std::vector<int>*>> order;
  for (const auto& [key, members] : cells)
    if (static_cast<int>(members.size()) >= p.min_piece_points) order.push_back({static_cast<int>(members.size()), &members});
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<TriangleMesh> pieces;
  std::vector<Eigen::Vector3d> pts;
  for (const auto& [count, members] : order) {
    if (static_cast<int>(pieces.size()) >= p.max_pieces) break;
    pts.clear();
    for (int i : *members) {
      pts.push_back(front[static_cast<size_t>(i)]);
      pts.push_back(behind[static_cast<size_t>(i)]);
    }
    TriangleMesh hull = convex_hull(pts);
    if (!hull.empty() && mass_properties(hull).volume > 1e-9) pieces.push_back(std::move(hull));
  }
  return pieces;
}

// The points' copies `shell` further along the camera's rays, kept above the table.
std::vector<Eigen::Vector3d> pushed_behind(const std::vector<Eigen::Vector3d>& p_T, const Eigen::Vector3d& p_TCamera,
                                           double shell) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(p_T.size());
  for (const Eigen::Vector3d& p : p_T) {
    Eigen::Vector3d q = p + shell * (p - p_TCamera).normalized();
    q.z() = std::max(q.z(), kTableGap);
    out.push_back(q);
  }
  return out;
}

// The fitted primitive as one convex piece (a sphere of 12 x 24 vertices, a
// 32-sided prism, a box), its lowest point lifted or lowered onto the table.
TriangleMesh primitive_piece(const PrimitiveFit& f) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Eigen::Vector3d> pts;
  if (f.kind == PrimitiveFit::Kind::kSphere) {
    const int n_lat = 12, n_lon = 24;
    for (int i = 0; i <= n_lat; ++i) {
      const double th = kPi * i / n_lat;
      for (int j = 0; j < (i == 0 || i == n_lat ? 1 : n_lon); ++j) {
        const double ph = 2 * kPi * j / n_lon;
        pts.push_back(f.centre + f.radius * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
      }
    }
  } else if (f.kind == PrimitiveFit::Kind::kBox) {
    const Eigen::Vector3d u = f.axis.normalized(), v = Eigen::Vector3d::UnitZ().cross(u);
    for (double a : {-0.5, 0.5})
      for (double b : {-0.5, 0.5})
        for (double c : {-0.5, 0.5}) pts.push_back(f.centre + a * f.size.x() * u + b * f.size.y() * v + c * f.size.z() * Eigen::Vector3d::UnitZ());
  } else {
    const Eigen::Vector3d u = f.axis.normalized();
    const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
    for (int j = 0; j < 32; ++j) {
      const double ph = 2 * kPi * j / 32;
      const Eigen::Vector3d rim = f.radius * (std::cos(ph) * e1 + std::sin(ph) * e2);
      for (double s : {-0.5, 0.5}) pts.push_back(f.centre + s * f.length * u + rim);
    }
  }
  double z_lo = INFINITY;
  for (const Eigen::Vector3d& p : pts) z_lo = std::min(z_lo, p.z());
  for (Eigen::Vector3d& p : pts) p.z() += kTableGap - z_lo;
  return convex_hull(pts);
}

// The object of the stand-in from its pieces: its mass from the hull of
// `hull_points` (of the pieces when that is flat or empty) at the assumed
// density, its inertia that solid's; the table under it; at rest where seen.
ViewProxy finish_proxy(ViewProxy proxy, std::vector<TriangleMesh> pieces, int front_pieces, int back_pieces,
                       const std::vector<Eigen::Vector3d>& hull_points, const ViewProxyParams& params) {
  proxy.front_pieces = front_pieces;
  proxy.back_pieces = back_pieces;
  ObjectModel& o = proxy.object;
  o.name = "view_proxy";
  o.pieces = std::move(pieces);
  for (const TriangleMesh& piece : o.pieces) append_mesh(o.visual, piece);
  const TriangleMesh hull = hull_points.empty() ? TriangleMesh{} : convex_hull(hull_points);
  MassProperties mp = hull.empty() ? MassProperties{} : mass_properties(hull);
  if (!(mp.volume > 1e-9)) {
    std::vector<MassProperties> parts;
    for (const TriangleMesh& piece : o.pieces) parts.push_back(mass_properties(piece));
    mp = combine(parts);
  }
  o.volume = mp.volume;
  o.mass = std::clamp(params.density * mp.volume, params.min_mass, params.max_mass);
  o.com = mp.com;
  o.inertia = mp.inertia * (o.mass / mp.volume);

  const Eigen::AlignedBox3d b = bounds(o.visual);
  proxy.scene.table.size = Eigen::Vector2d(2.0, 2.0);
  proxy.scene.table.center = b.center().head<2>();
  proxy.scene.object.name = o.name;
  proxy.settled.X_WO = Pose::Identity();
  proxy.settled.at_rest = true;
  proxy.settled.lowest_z = b.min().z();
  return proxy;
}

}  // namespace

ViewProxy make_view_proxy(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector4d& table,
                          const Eigen::Vector3d& p_WCamera, const ViewProxyParams& params) {
  const std::string where = "the view's object points";
  if (!(params.cell > 0) || !(params.shell > 0) || params.overlap < 0 || !(params.density > 0) ||
      !(params.min_mass > 0) || params.max_mass < params.min_mass || params.max_pieces < 1)
    throw InputError(where, "view proxy parameters out of range");
  const Eigen::Vector3d n = table.head<3>().normalized();
  const double d = table[3] / table.head<3>().norm();
  // Frame T: the table's top z = 0, origin under the points' centroid.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : p_W) c += p;
  if (!p_W.empty()) c /= static_cast<double>(p_W.size());
  Pose X_WT = Pose::Identity();
  X_WT.linear().col(2) = n;
  X_WT.linear().col(0) = n.unitOrthogonal();
  X_WT.linear().col(1) = n.cross(X_WT.linear().col(0));
  X_WT.translation() = c - (n.dot(c) + d) * n;
  ViewProxy proxy;
  proxy.X_TW = X_WT.inverse();

  std::vector<Eigen::Vector3d> front;
  front.reserve(p_W.size());
  for (const Eigen::Vector3d& p : p_W) {
    const Eigen::Vector3d q = proxy.X_TW * p;
    if (q.allFinite() && q.z() > kTableGap) front.push_back(q);
  }
  const Eigen::Vector3d cam = proxy.X_TW * p_WCamera;
  if (params.primitives && !front.empty()) {
    proxy.primitive = fit_resting_primitive(front, cam, params.fit, &proxy.sphere_fit, &proxy.cylinder_fit,
                                            &proxy.standing_fit, &proxy.box_fit);
    if (proxy.primitive.kind != PrimitiveFit::Kind::kNone) {
      TriangleMesh piece = primitive_piece(proxy.primitive);
      if (piece.empty() || !(mass_properties(piece).volume > 1e-9)) proxy.primitive = PrimitiveFit{};
      else return finish_proxy(std::move(proxy), {std::move(piece)}, 1, 0, {}, params);
    }
  }
  // The view loses the object's lowest centimetre with the table's points (plane_fit's
  // threshold): an object resting on the table reaches down to it.
  double z_min = INFINITY;
  for (const Eigen::Vector3d& q : front) z_min = std::min(z_min, q.z());
  if (z_min < params.rest_height) {
    const std::size_t n_seen = front.size();
    for (std::size_t i = 0; i < n_seen; ++i)
      if (front[i].z() < z_min + params.base_band) front.push_back({front[i].x(), front[i].y(), kTableGap});
  }
  const std::vector<Eigen::Vector3d> front_behind = pushed_behind(front, cam, params.shell);
  std::vector<TriangleMesh> pieces = surface_pieces(front, front_behind, params);
  proxy.front_pieces = static_cast<int>(pieces.size());
  if (pieces.empty()) throw InputError(where, "too few points above the table to build a stand-in object");

  // The back: the front turned half a turn about a vertical axis behind it, and its shell with it.
  std::vector<Eigen::Vector3d> hull_points = front;
  const std::optional<Eigen::Vector3d> axis =
      params.back ? unseen_axis(front, cam, Eigen::Vector3d::UnitZ()) : std::nullopt;
  if (axis) {
    const std::vector<Eigen::Vector3d> back = turned_about_axis(front, *axis, Eigen::Vector3d::UnitZ());
    const std::vector<Eigen::Vector3d> back_behind = turned_about_axis(front_behind, *axis, Eigen::Vector3d::UnitZ());
    std::vector<TriangleMesh> more = surface_pieces(back, back_behind, params);
    proxy.back_pieces = static_cast<int>(more.size());
    for (TriangleMesh& m : more) pieces.push_back(std::move(m));
    hull_points.insert(hull_points.end(), back.begin(), back.end());
  }

  const int n_front = proxy.front_pieces, n_back = proxy.back_pieces;
  return finish_proxy(std::move(proxy), std::move(pieces), n_front, n_back, hull_points, params);
}

}  // namespace gengrasp::sim
