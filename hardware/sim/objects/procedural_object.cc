#include "hardware/sim/objects/procedural_object.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/common/error.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "hardware/sim/objects/procedural_object_parts.h"

namespace gengrasp::sim {
namespace {

using parts::add_circle;
using parts::arc_tube;
using parts::frustum_piece;
using parts::kPi;
using parts::kSegments;
using parts::on_circle;
using parts::Params;
using parts::require;

// Defaults merged with the user's values; unknown keys and bad sizes throw.
Params resolve(const Params& defaults, const Params& user, const std::string& name,
               const std::string& where) {
  Params p = defaults;
  for (const auto& [key, value] : user) {
    if (!p.count(key)) {
      std::string known;
      for (const auto& [k, v] : defaults) known += (known.empty() ? "" : ", ") + k;
      throw InputError(where, "procedural object '" + name + "' has no parameter '" + key +
                                  "' (known: " + known + ")");
    }
    // Every parameter is a length in metres; a graspable object is well under a metre (a bottle
    // of radius 5 m took seconds to build and decompose: issue 19's bound on physical ranges).
    constexpr double kMaxLength = 1.0;
    if (!std::isfinite(value) || value <= 0.0 || value > kMaxLength)
      throw InputError(where, "procedural parameter '" + key + "' must be a length in (0, 1] m, got " +
                                  std::to_string(value));
    p[key] = value;
  }
  return p;
}

TriangleMesh hull_of(const std::vector<Eigen::Vector3d>& pts) { return convex_hull(pts); }

ProceduralObject make_box(const Params& p) {
  const Eigen::Vector3d size(p.at("size_x"), p.at("size_y"), p.at("size_z"));
  ProceduralObject o;
  o.visual = transform_mesh(make_pose(0, 0, 0.5 * size.z(), 1, 0, 0, 0), make_box_mesh(size));
  o.pieces = {o.visual};
  return o;
}

ProceduralObject make_cylinder(const Params& p) {
  const double r = p.at("radius"), h = p.at("height");
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {r, 0}, {r, h}, {0, h}}, kSegments);
  o.pieces = {hull_of(o.visual.vertices)};
  return o;
}

ProceduralObject make_ball(const Params& p) {
  const double r = p.at("radius");
  std::vector<Eigen::Vector2d> profile;
  const int rings = 24;
  for (int i = 0; i <= rings; ++i) {
    const double phi = kPi * i / rings;
    profile.emplace_back(i == 0 || i == rings ? 0.0 : r * std::sin(phi), r - r * std::cos(phi));
  }
  ProceduralObject o;
  o.visual = lathe(profile, 48);
  o.pieces = {hull_of(o.visual.vertices)};
  return o;
}

ProceduralObject make_bottle(const Params& p, const std::string& where) {
  const double r = p.at("radius"), h = p.at("height"), rn = p.at("neck_radius");
  const double hn = p.at("neck_height"), hs = p.at("shoulder_height");
  const double hb = h - hn - hs;  // height of the body
  require(rn < r, where, "bottle neck_radius must be smaller than radius");
  require(hb > 0, where, "bottle height must exceed neck_height + shoulder_height");
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {r, 0}, {r, hb}, {rn, hb + hs}, {rn, h}, {0, h}}, kSegments);
  o.pieces = {frustum_piece(r, 0, r, hb), frustum_piece(r, hb, rn, hb + hs),
              frustum_piece(rn, hb + hs, rn, h)};
  return o;
}

ProceduralObject make_mug(const Params& p, const std::string& where) {
  const double R = p.at("radius"), H = p.at("height"), w = p.at("wall"), tb = p.at("bottom");
  const double ra = p.at("handle_radius"), rt = p.at("handle_thickness");
  const double Ri = R - w;
  require(w < R && tb < H, where, "mug wall must be thinner than radius and bottom lower than height");
  require(2 * ra + 2 * rt < H, where, "mug handle does not fit its height");
  ProceduralObject o;
  o.visual = lathe({{0, 0}, {R, 0}, {R, H}, {Ri, H}, {Ri, tb}, {0, tb}}, kSegments);
  // The handle's arc is centred just inside the wall so its ends sink into it.
  const double cx = R - 0.5 * w, cz = 0.5 * H;
  append_mesh(o.visual, arc_tube(cx, cz, ra, -kPi / 2, kPi / 2, rt, 24, 16));
  // Wall: sectors, each the hull of its outer arc (several points) and inner chord.
  const int sectors = 16;
  for (int s = 0; s < sectors; ++s) {
    const double t0 = 2 * kPi * s / sectors, t1 = 2 * kPi * (s + 1) / sectors;
    std::vector<Eigen::Vector3d> pts;
    for (double z : {0.0, H}) {
      for (int k = 0; k <= 4; ++k) pts.push_back(on_circle(R, t0 + (t1 - t0) * k / 4, z));
      pts.push_back(on_circle(Ri, t0, z));
      pts.push_back(on_circle(Ri, t1, z));
    }
    o.pieces.push_back(hull_of(pts));
  }
  o.pieces.push_back(frustum_piece(Ri, 0, Ri, tb));
  // Handle: the tube in straight segments.
  const int segs = 6;
  for (int s = 0; s < segs; ++s) {
    std::vector<Eigen::Vector3d> pts;
    for (double a : {-kPi / 2 + kPi * s / segs, -kPi / 2 + kPi * (s + 1) / segs}) {
      const Eigen::Vector3d c(cx + ra * std::cos(a), 0, cz + ra * std::sin(a));
      const Eigen::Vector3d radial(std::cos(a), 0, std::sin(a));
      for (int k = 0; k < 12; ++k) {
        const double b = 2 * kPi * k / 12;
        pts.push_back(c + rt * (std::cos(b) * radial + std::sin(b) * Eigen::Vector3d::UnitY()));
      }
    }
    o.pieces.push_back(hull_of(pts));
  }
  return o;
}

ProceduralObject make_bowl(const Params& p, const std::string& where) {
  const double R = p.at("radius"), H = p.at("height"), w = p.at("wall"), rf = p.at("foot_radius");
  require(rf + w < R && w < H, where, "bowl foot_radius + wall must be below radius, wall below height");
  // Outer and inner surfaces: quarter ellipses from the foot (or the inner
  // bottom) to the rim, parametrised by t in [0, pi/2].
  auto outer = [&](double t) { return Eigen::Vector2d(rf + (R - rf) * std::sin(t), H * (1 - std::cos(t))); };
  auto inner = [&](double t) {
    return Eigen::Vector2d((R - w) * std::sin(t), w + (H - w) * (1 - std::cos(t)));
  };
  const int n = 16;
  std::vector<Eigen::Vector2d> profile{{0, 0}};
  for (int i = 0; i <= n; ++i) profile.push_back(outer(0.5 * kPi * i / n));
  for (int i = n; i >= 1; --i) profile.push_back(inner(0.5 * kPi * i / n));
  profile.emplace_back(0, w);
  ProceduralObject o;
  o.visual = lathe(profile, kSegments);
  // Shell patches: sectors around the axis times bands from bottom to rim.
  const int sectors = 12, bands = 4;
  for (int b = 0; b < bands; ++b)
    for (int s = 0; s < sectors; ++s) {
      std::vector<Eigen::Vector3d> pts;
      for (int i = 0; i <= 2; ++i)
        for (int j = 0; j <= 2; ++j) {
          const double t = 0.5 * kPi * (b + 0.5 * i) / bands;
          const double th = 2 * kPi * (s + 0.5 * j) / sectors;
          const Eigen::Vector2d po = outer(t), pi = inner(t);
          pts.push_back(on_circle(po.x(), th, po.y()));
          pts.push_back(on_circle(pi.x(), th, pi.y()));
        }
      o.pieces.push_back(hull_of(pts));
    }
  o.pieces.push_back(frustum_piece(rf, 0, rf, w));
  return o;
}

struct Entry {
  Params defaults;
  double mass;
  std::function<ProceduralObject(const Params&, const std::string&)> make;
};

const std::map<std::string, Entry>& registry() {
  static const std::map<std::string, Entry> r = {
      {"box", {{{"size_x", 0.08}, {"size_y", 0.12}, {"size_z", 0.18}}, 0.40,
               [](const Params& p, const std::string&) { return make_box(p); }}},
      {"cylinder", {{{"radius", 0.045}, {"height", 0.18}}, 0.45,
                    [](const Params& p, const std::string&) { return make_cylinder(p); }}},
      {"can", {{{"radius", 0.05}, {"height", 0.15}}, 0.50,
               [](const Params& p, const std::string&) { return make_cylinder(p); }}},
      {"ball", {{{"radius", 0.06}}, 0.20, [](const Params& p, const std::string&) { return make_ball(p); }}},
      {"bottle", {{{"radius", 0.045}, {"height", 0.28}, {"neck_radius", 0.017}, {"neck_height", 0.07},
                   {"shoulder_height", 0.05}}, 0.60, make_bottle}},
      {"mug", {{{"radius", 0.055}, {"height", 0.13}, {"wall", 0.006}, {"bottom", 0.008},
                {"handle_radius", 0.04}, {"handle_thickness", 0.009}}, 0.35, make_mug}},
      {"bowl", {{{"radius", 0.10}, {"height", 0.075}, {"wall", 0.006}, {"foot_radius", 0.045}}, 0.30,
                make_bowl}},
      {"cup", {{{"radius", 0.05}, {"bottom_radius", 0.036}, {"height", 0.11}, {"wall", 0.005}, {"bottom", 0.008}},
               0.22, parts::make_cup}},
      {"saucepan", {{{"radius", 0.09}, {"height", 0.10}, {"wall", 0.004}, {"bottom", 0.006},
                     {"handle_length", 0.17}, {"handle_width", 0.025}, {"handle_thickness", 0.012},
                     {"handle_height", 0.085}}, 0.70, parts::make_saucepan}},
      {"kettle", {{{"radius", 0.08}, {"top_radius", 0.06}, {"height", 0.16}, {"shoulder_height", 0.05},
                   {"handle_radius", 0.045}, {"handle_thickness", 0.009}, {"spout_radius", 0.012},
                   {"spout_length", 0.07}}, 0.80, parts::make_kettle}},
      {"funnel", {{{"radius", 0.08}, {"height", 0.09}, {"stem_radius", 0.013}, {"stem_height", 0.06},
                   {"wall", 0.003}}, 0.12, parts::make_funnel}},
      {"spray_can", {{{"radius", 0.034}, {"height", 0.19}, {"cap_radius", 0.029}, {"cap_height", 0.045},
                      {"nozzle", 0.012}}, 0.35, parts::make_spray_can}},
      {"half_pipe", {{{"radius", 0.055}, {"length", 0.25}, {"wall", 0.004}}, 0.20, parts::make_half_pipe}},
      {"wedge", {{{"length", 0.20}, {"width", 0.05}, {"height", 0.075}, {"low_height", 0.045}}, 0.35,
                 parts::make_wedge}},
      {"tin", {{{"size_x", 0.14}, {"size_y", 0.09}, {"height", 0.09}, {"corner_radius", 0.02}, {"lip", 0.004},
                {"lip_height", 0.006}}, 0.60, parts::make_tin}},
      {"tube", {{{"radius", 0.02}, {"height", 0.25}}, 0.12,
                [](const Params& p, const std::string&) { return make_cylinder(p); }}},
  };
  return r;
}

}  // namespace

std::vector<std::string> procedural_names() {
  std::vector<std::string> names;
  for (const auto& [name, e] : registry()) names.push_back(name);
  return names;
}

ProceduralObject make_procedural(const std::string& name, const Params& params, const std::string& where) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : procedural_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(where, "unknown procedural object '" + name + "' (known: " + known + ")");
  }
  const Params p = resolve(it->second.defaults, params, name, where);
  ProceduralObject o = it->second.make(p, where);
  // The default mass belongs to the default size; scale it with the volume.
  const ProceduralObject ref = it->second.make(it->second.defaults, where);
  double v = 0, v_ref = 0;
  for (const auto& piece : o.pieces) v += mass_properties(piece).volume;
  for (const auto& piece : ref.pieces) v_ref += mass_properties(piece).volume;
  o.default_mass = it->second.mass * (v_ref > 0 ? v / v_ref : 1.0);
  return o;
}

TriangleMesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  TriangleMesh m;
  const int n = static_cast<int>(profile.size());
  // ring[i]: first vertex of profile point i (a single vertex on the axis).
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) {
    ring[i] = static_cast<int>(m.vertices.size());
    const bool pole = profile[i].x() <= 0.0;
    for (int j = 0; j < (pole ? 1 : segments); ++j)
      m.vertices.push_back(on_circle(profile[i].x(), 2 * kPi * j / segments, profile[i].y()));
  }
  auto vertex = [&](int i, int j) { return profile[i].x() <= 0.0 ? ring[i] : ring[i] + j % segments; };
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a0 = vertex(i, j), a1 = vertex(i, j + 1), b0 = vertex(i + 1, j), b1 = vertex(i + 1, j + 1);
      if (a0 != a1) m.triangles.emplace_back(a0, a1, b0);
      if (b0 != b1) m.triangles.emplace_back(a1, b1, b0);
    }
  return m;
}

}  // namespace gengrasp::sim
