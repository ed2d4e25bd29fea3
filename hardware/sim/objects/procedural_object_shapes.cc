// The household kinds of procedural objects (cup, saucepan, kettle, funnel,
// spray can, half pipe, wedge, tin): each a closed visual surface, possibly of
// several overlapping closed parts, and convex collision pieces made by
// construction. Parameters and masses: procedural_object.h.
#include <algorithm>
#include <cmath>

#include "core/geometry/convex_hull.h"
#include "hardware/sim/objects/procedural_object_parts.h"

namespace gengrasp::sim::parts {
namespace {

// A closed box of the given size centred at c.
TriangleMesh box_at(const Eigen::Vector3d& size, const Eigen::Vector3d& c) {
  return transform_mesh(make_pose(c.x(), c.y(), c.z(), 1, 0, 0, 0), make_box_mesh(size));
}

// Corners of a rounded rectangle (sx by sy, corner radius rc, 8 steps a
// corner) at height z, counter-clockwise.
void add_rounded_rect(std::vector<Eigen::Vector3d>& pts, double sx, double sy, double rc, double z) {
  const double cx[4] = {1, -1, -1, 1}, cy[4] = {1, 1, -1, -1};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= 8; ++k) {
      const double t = 0.5 * kPi * (c + k / 8.0);
      pts.emplace_back(cx[c] * (0.5 * sx - rc) + rc * std::cos(t), cy[c] * (0.5 * sy - rc) + rc * std::sin(t), z);
    }
}

}  // namespace

// Cup: a tapered open shell (a frustum, wider at the rim) with a flat bottom.
ProceduralObject make_cup(const Params& p, const std::string& where) {
  const double rt = p.at("radius"), rb = p.at("bottom_radius"), H = p.at("height");
  const double w = p.at("wall"), tb = p.at("bottom");
  require(w < rb && rb <= rt, where, "cup wall must be thinner than bottom_radius, bottom_radius <= radius");
  require(tb < H, where, "cup bottom must be lower than its height");
  const double rib = rb + (rt - rb) * tb / H - w;  // inner radius at the inner bottom
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {rb, 0}, {rt, H}, {rt - w, H}, {rib, tb}, {0, tb}}, kSegments);
  o.pieces = wall_pieces({rb, 0}, {rt, H}, {rb - w, 0}, {rt - w, H}, 16);
  o.pieces.push_back(frustum_piece(rb - w, 0, rib, tb));
  return o;
}

// Saucepan: an open cylindrical pot with a long straight handle along +x.
ProceduralObject make_saucepan(const Params& p, const std::string& where) {
  const double R = p.at("radius"), H = p.at("height"), w = p.at("wall"), tb = p.at("bottom");
  const double L = p.at("handle_length"), hw = p.at("handle_width"), ht = p.at("handle_thickness");
  const double hz = p.at("handle_height");
  const double Ri = R - w;
  require(w < R && tb < H, where, "saucepan wall must be thinner than radius and bottom lower than height");
  require(hw < R, where, "saucepan handle_width must be below radius");
  require(hz > 0.5 * ht && hz + 0.5 * ht <= H, where, "saucepan handle must lie within the pot's height");
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {R, 0}, {R, H}, {Ri, H}, {Ri, tb}, {0, tb}}, kSegments);
  // The handle starts inside the wall (its inner end sinks into it).
  const double x0 = R - 0.5 * w, x1 = R + L;
  const TriangleMesh handle = box_at({x1 - x0, hw, ht}, {0.5 * (x0 + x1), 0, hz});
  append_mesh(o.visual, handle);
  o.pieces = wall_pieces({R, 0}, {R, H}, {Ri, 0}, {Ri, H}, 16);
  o.pieces.push_back(frustum_piece(Ri, 0, Ri, tb));
  o.pieces.push_back(handle);
  return o;
}

// Kettle: a closed body (a cylinder narrowing at the shoulder), an arched
// handle over the top in the xz-plane, and a short tapered spout along +x.
ProceduralObject make_kettle(const Params& p, const std::string& where) {
  const double R = p.at("radius"), Rt = p.at("top_radius"), H = p.at("height"), hs = p.at("shoulder_height");
  const double ra = p.at("handle_radius"), rt = p.at("handle_thickness");
  const double rs = p.at("spout_radius"), ls = p.at("spout_length");
  require(Rt < R && hs < H, where, "kettle top_radius must be below radius, shoulder_height below height");
  require(rt < ra && ra + rt < Rt, where, "kettle handle must be thicker than zero and fit the top");
  require(1.2 * rs < 0.25 * R && 1.2 * rs < 0.2 * H, where, "kettle spout_radius is too large for its body");
  const double hb = H - hs;
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {R, 0}, {R, hb}, {Rt, H}, {0, H}}, kSegments);
  o.pieces = {frustum_piece(R, 0, R, hb), frustum_piece(R, hb, Rt, H)};
  // Arch: centred on the top, its ends 0.25 rad below it, sunk into the shoulder.
  const double d = 0.25;
  append_mesh(o.visual, arc_tube(0, H, ra, -d, kPi + d, rt, 32, 16));
  for (auto& piece : arc_tube_pieces(0, H, ra, -d, kPi + d, rt, 8)) o.pieces.push_back(std::move(piece));
  // Spout: leaves the wall at 40% of the height, 45 degrees up, its root inside.
  const Eigen::Vector3d dir(std::sqrt(0.5), 0, std::sqrt(0.5)), exit(R, 0, 0.4 * H);
  const TriangleMesh spout = rod(exit - 0.35 * R * dir, 1.2 * rs, exit + ls * dir, rs, 16);
  append_mesh(o.visual, spout);
  o.pieces.push_back(spout);
  return o;
}

// Funnel: a thin conical shell resting on its mouth (z = 0), narrowing to a
// stem on top; open at both ends.
ProceduralObject make_funnel(const Params& p, const std::string& where) {
  const double R = p.at("radius"), hc = p.at("height"), rs = p.at("stem_radius");
  const double hs = p.at("stem_height"), w = p.at("wall");
  require(rs < R, where, "funnel stem_radius must be below radius");
  require(w < rs, where, "funnel wall must be thinner than stem_radius");
  const double H = hc + hs;
  ProceduralObject o;
  // The wall's cross-section, counter-clockwise in (r, z): wall measured across r.
  o.visual = lathe_loop({{R - w, 0}, {R, 0}, {rs, hc}, {rs, H}, {rs - w, H}, {rs - w, hc}}, kSegments);
  o.pieces = wall_pieces({R, 0}, {rs, hc}, {R - w, 0}, {rs - w, hc}, 16);
  for (auto& piece : wall_pieces({rs, hc}, {rs, H}, {rs - w, hc}, {rs - w, H}, 8))
    o.pieces.push_back(std::move(piece));
  return o;
}

// Spray can: a cylinder, a narrower cap on it and a small nozzle on the cap.
ProceduralObject make_spray_can(const Params& p, const std::string& where) {
  const double R = p.at("radius"), hb = p.at("height"), rc = p.at("cap_radius");
  const double hc = p.at("cap_height"), n = p.at("nozzle");
  require(rc < R, where, "spray_can cap_radius must be below radius");
  require(n < rc, where, "spray_can nozzle must be smaller than cap_radius");
  const double H = hb + hc;
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {R, 0}, {R, hb}, {rc, hb}, {rc, H}, {0, H}}, kSegments);
  // Nozzle: a small block off-centre on the cap, sunk 0.1 n into it.
  const TriangleMesh nozzle = box_at({n, 0.8 * n, 0.8 * n}, {0.4 * rc, 0, H + 0.3 * n});
  append_mesh(o.visual, nozzle);
  o.pieces = {frustum_piece(R, 0, R, hb), frustum_piece(rc, hb, rc, H), nozzle};
  return o;
}

// Half pipe (guttering): the lower half of a cylindrical shell, axis along x
// at height radius, open side up; its lowest line lies on z = 0.
ProceduralObject make_half_pipe(const Params& p, const std::string& where) {
  const double R = p.at("radius"), L = p.at("length"), w = p.at("wall");
  require(w < R, where, "half_pipe wall must be thinner than radius");
  const int steps = 48, segs = 12;  // arc steps of the surface; pieces
  auto point = [&](double r, int i) {
    const double t = kPi + kPi * i / steps;
    return Eigen::Vector2d(r * std::cos(t), R + r * std::sin(t));
  };
  std::vector<Eigen::Vector2d> outer, inner;
  for (int i = 0; i <= steps; ++i) {
    outer.push_back(point(R, i));
    inner.push_back(point(R - w, i));
  }
  ProceduralObject o;
  o.visual = extrude_band_x(outer, inner, -0.5 * L, 0.5 * L);
  const int sub = steps / segs;
  for (int s = 0; s < segs; ++s) {
    std::vector<Eigen::Vector3d> pts;
    for (double x : {-0.5 * L, 0.5 * L}) {
      for (int k = 0; k <= sub; ++k) pts.emplace_back(x, outer[s * sub + k].x(), outer[s * sub + k].y());
      for (int i : {s * sub, (s + 1) * sub}) pts.emplace_back(x, inner[i].x(), inner[i].y());
    }
    o.pieces.push_back(convex_hull(pts));
  }
  return o;
}

// Wedge (stapler-like): a long low block along x whose top slopes from
// `height` at -x down to `low_height` at +x (a trapezoid prism, convex).
ProceduralObject make_wedge(const Params& p, const std::string& where) {
  const double L = p.at("length"), W = p.at("width"), H = p.at("height"), h = p.at("low_height");
  require(h <= H, where, "wedge low_height must not exceed height");
  std::vector<Eigen::Vector3d> pts;
  for (double y : {-0.5 * W, 0.5 * W}) {
    pts.emplace_back(-0.5 * L, y, 0);
    pts.emplace_back(0.5 * L, y, 0);
    pts.emplace_back(0.5 * L, y, h);
    pts.emplace_back(-0.5 * L, y, H);
  }
  ProceduralObject o;
  o.visual = convex_hull(pts);
  o.pieces = {o.visual};
  return o;
}

// Tin (a ham tin): a rounded-rectangle box with a rim protruding by `lip`
// around its bottom and top edges (the seams), each lip_height high.
ProceduralObject make_tin(const Params& p, const std::string& where) {
  const double sx = p.at("size_x"), sy = p.at("size_y"), H = p.at("height");
  const double rc = p.at("corner_radius"), lip = p.at("lip"), hl = p.at("lip_height");
  require(rc < 0.5 * std::min(sx, sy), where, "tin corner_radius must be below half its smaller side");
  require(2 * hl < H, where, "tin lip_height must be below half its height");
  auto slab = [&](double grow, double z0, double z1) {
    std::vector<Eigen::Vector3d> pts;
    add_rounded_rect(pts, sx + 2 * grow, sy + 2 * grow, rc + grow, z0);
    add_rounded_rect(pts, sx + 2 * grow, sy + 2 * grow, rc + grow, z1);
    return convex_hull(pts);
  };
  ProceduralObject o;
  o.pieces = {slab(0, 0, H), slab(lip, 0, hl), slab(lip, H - hl, H)};
  for (const auto& piece : o.pieces) append_mesh(o.visual, piece);
  return o;
}

}  // namespace gengrasp::sim::parts
