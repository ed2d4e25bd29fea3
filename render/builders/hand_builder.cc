#include "render/builders/hand_builder.h"

#include "render/scene/color.h"

namespace gengrasp::render {
namespace {

// A core mesh (double vertices, int triangles) as a render mesh.
DisplayMesh from_core_mesh(const gengrasp::TriangleMesh& m, const Color& color) {
  DisplayMesh out;
  out.color = color;
  out.vertices.reserve(m.vertices.size());
  for (const auto& v : m.vertices) out.vertices.push_back(v.cast<float>());
  const auto n = static_cast<int>(m.vertices.size());
  for (const auto& t : m.triangles)
    if (t.minCoeff() >= 0 && t.maxCoeff() < n)
      out.triangles.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                               static_cast<std::uint32_t>(t[2])});
  out.normals = compute_vertex_normals(out);
  return out;
}

}  // namespace

DisplayMesh shape_mesh(const Shape& shape, const Color& color, const Tessellation& t) {
  DisplayMesh m_S;
  switch (shape.type) {
    case ShapeType::kBox:
      m_S = make_box(shape.box_size, color);
      break;
    case ShapeType::kCylinder:
      m_S = make_cylinder(shape.radius, shape.length, color, t);
      break;
    case ShapeType::kSphere:
      m_S = make_sphere(shape.radius, color, t);
      break;
    case ShapeType::kMesh:
      if (!shape.mesh) return DisplayMesh{};
      m_S = from_core_mesh(shape.mesh->mesh(), color);
      break;
  }
  return transform_mesh(shape.X_LS, m_S);
}

Node make_hand_node(const HandModel& model, const HandWorkspace& ws, const Pose& X_WH,
                    const HandStyle& style) {
  Node hand(model.name().empty() ? std::string("hand") : model.name(), X_WH, style.layer);
  const Pose X_HW = X_WH.inverse();
  for (int i = 0; i < model.num_links(); ++i) {
    const HandLink& link = model.link(i);
    Node node(link.name, X_HW * ws.X_WL[i]);
    const Color color = style.colour_by_link ? categorical_color(i) : style.color;
    bool has_visual = false;
    for (const Shape& s : link.visual) has_visual = has_visual || s.has_geometry();
    const auto& shapes = style.prefer_visual && has_visual ? link.visual : link.collision;
    for (const Shape& s : shapes) {
      DisplayMesh m = shape_mesh(s, color, style.tessellation);
      if (m.triangles.empty()) continue;
      m.opacity = style.opacity;
      node.add(std::move(m));
    }
    if (style.frame_length > 0) node.add(CoordinateFrame{style.frame_length});
    hand.add_child(std::move(node));
  }
  return hand;
}

Node make_hand_structure_node(const HandModel& model, const HandWorkspace& ws, const Pose& X_WH,
                              const HandStructure& hs, double reach) {
  Node structure("structure", X_WH, "structure");
  const Eigen::Vector3d from = palm_centre_H(model);
  Arrow palm;
  palm.tail = from;
  palm.head = from + reach * hs.palm_normal_H;
  palm.color = colors::kBlue;
  structure.add(palm);
  TextLabel palm_label;
  palm_label.position = palm.head;
  palm_label.text = "palm faces";
  palm_label.color = colors::kBlue;
  structure.add(palm_label);
  if (hs.thumb >= 0) {
    const int tip = hs.chains[static_cast<std::size_t>(hs.thumb)].tip;
    TextLabel thumb;
    thumb.position = X_WH.inverse() * ws.X_WL[static_cast<std::size_t>(tip)].translation();
    thumb.text = "thumb";
    thumb.color = colors::kRed;
    structure.add(thumb);
  }
  return structure;
}

}  // namespace gengrasp::render
