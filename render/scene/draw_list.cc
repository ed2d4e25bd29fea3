#include "render/scene/draw_list.h"

#include <type_traits>
#include <variant>

namespace gengrasp::render {
namespace {

struct Context {
  const Scene& scene;
  const FlattenParams& params;
  DrawList& out;
};

void add_mesh(const DisplayMesh& m, const Pose& X_WN, const std::string& path, DrawList& out) {
  if (m.vertices.empty() || m.triangles.empty()) return;
  DrawMesh d;
  d.node = path;
  d.opacity = m.opacity;
  const std::vector<Eigen::Vector3f> n_N =
      m.normals.size() == m.vertices.size() ? m.normals : compute_vertex_normals(m);
  const Eigen::Matrix3f R = X_WN.linear().cast<float>();
  const Eigen::Vector3f p = X_WN.translation().cast<float>();
  d.p_W.reserve(m.vertices.size());
  d.n_W.reserve(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    d.p_W.push_back(R * m.vertices[i] + p);
    d.n_W.push_back((R * n_N[i]).normalized());
  }
  if (m.vertex_colors.size() == m.vertices.size())
    d.colors = m.vertex_colors;
  else
    d.colors.assign(m.vertices.size(), m.color);
  const auto n = static_cast<std::uint32_t>(m.vertices.size());
  d.triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles)
    if (t[0] < n && t[1] < n && t[2] < n) d.triangles.push_back(t);
  out.meshes.push_back(std::move(d));
}

void add_points(const PointSet& s, const Pose& X_WN, const std::string& path, DrawList& out) {
  if (s.positions.empty()) return;
  DrawPoints d;
  d.node = path;
  d.opacity = s.opacity;
  const Eigen::Matrix3f R = X_WN.linear().cast<float>();
  const Eigen::Vector3f p = X_WN.translation().cast<float>();
  const bool own_colors = s.colors.size() == s.positions.size();
  const bool own_sizes = s.sizes.size() == s.positions.size();
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    if (!s.positions[i].allFinite()) continue;  // clouds carry NaN for missing depth
    d.p_W.push_back(R * s.positions[i] + p);
    d.colors.push_back(own_colors ? s.colors[i] : s.color);
    d.sizes.push_back(own_sizes ? s.sizes[i] : s.size);
  }
  out.points.push_back(std::move(d));
}

void add_lines(const LineSet& s, const Pose& X_WN, const std::string& path, DrawList& out) {
  DrawLines d;
  d.node = path;
  d.width = s.width;
  d.opacity = s.opacity;
  const Eigen::Matrix3f R = X_WN.linear().cast<float>();
  const Eigen::Vector3f p = X_WN.translation().cast<float>();
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const auto& seg = s.segments[i];
    if (seg[0] >= s.points.size() || seg[1] >= s.points.size()) continue;
    d.p_W.push_back(R * s.points[seg[0]] + p);
    d.p_W.push_back(R * s.points[seg[1]] + p);
    d.colors.push_back(s.colors.size() == s.segments.size() ? s.colors[i] : s.color);
  }
  if (!d.p_W.empty()) out.lines.push_back(std::move(d));
}

void add_geometry(const Geometry& g, const Pose& X_WN, const std::string& path,
                  const Context& ctx) {
  std::visit(
      [&](const auto& item) {
        using T = std::decay_t<decltype(item)>;
        if constexpr (std::is_same_v<T, DisplayMesh>) {
          add_mesh(item, X_WN, path, ctx.out);
        } else if constexpr (std::is_same_v<T, PointSet>) {
          add_points(item, X_WN, path, ctx.out);
        } else if constexpr (std::is_same_v<T, LineSet>) {
          add_lines(item, X_WN, path, ctx.out);
        } else if constexpr (std::is_same_v<T, Arrow>) {
          add_mesh(make_arrow_mesh(item, ctx.params.arrow_tessellation), X_WN, path, ctx.out);
        } else if constexpr (std::is_same_v<T, CoordinateFrame>) {
          add_mesh(make_frame_mesh(item, ctx.params.arrow_tessellation), X_WN, path, ctx.out);
        } else if constexpr (std::is_same_v<T, TextLabel>) {
          DrawText d;
          d.node = path;
          const Eigen::Vector3d p_W = X_WN * item.position;
          d.p_W = p_W.cast<float>();
          d.label = item;
          ctx.out.texts.push_back(std::move(d));
        }
      },
      g);
}

void visit(const Node& n, const Pose& X_WP, const std::string& parent_layer,
           const std::string& parent_path, const Context& ctx) {
  const Pose X_WN = X_WP * n.X_PN;
  const std::string& layer = n.layer.empty() ? parent_layer : n.layer;
  const std::string path = parent_path.empty() ? n.name : parent_path + "/" + n.name;
  if (ctx.scene.layer_visible(layer))
    for (const Geometry& g : n.geometry) add_geometry(g, X_WN, path, ctx);
  for (const Node& c : n.children) visit(c, X_WN, layer, path, ctx);
}

}  // namespace

DrawList flatten(const Scene& scene, const FlattenParams& params) {
  DrawList out;
  const Context ctx{scene, params, out};
  visit(scene.root, Pose::Identity(), std::string(), std::string(), ctx);
  return out;
}

Eigen::AlignedBox3d bounds(const DrawList& list) {
  Eigen::AlignedBox3d b;  // empty
  for (const auto& m : list.meshes)
    for (const auto& p : m.p_W) b.extend(p.cast<double>());
  for (const auto& s : list.points)
    for (const auto& p : s.p_W) b.extend(p.cast<double>());
  for (const auto& l : list.lines)
    for (const auto& p : l.p_W) b.extend(p.cast<double>());
  for (const auto& t : list.texts) b.extend(t.p_W.cast<double>());
  return b;
}

Eigen::AlignedBox3d scene_bounds(const Scene& scene) { return bounds(flatten(scene)); }

}  // namespace gengrasp::render
