#include "render/builders/cluster_builder.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "render/scene/draw_list.h"
#include "render/scene/point_set.h"
#include "core/learning/cluster_report.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {
namespace {

// One panel's content in the link frame, before it is placed in the grid.
struct Panel {
  int cluster = -1;
  int link = -1;          // model link index
  Node content{"content"};
  Eigen::AlignedBox3d box_L;  // bounds of the content, link frame
  Eigen::Vector3d view_L = Eigen::Vector3d::UnitX();  // towards the eye, link frame
  Eigen::Vector3d up_L = Eigen::Vector3d::UnitZ();
};

// Towards the eye: from the link's centre towards the contact surface (so the
// kernels are in front of the link), tilted so the panel shows depth.
Eigen::Vector3d panel_view(const Eigen::Vector3d& link_centre, const Eigen::Vector3d& patch_centre) {
  Eigen::Vector3d dir = patch_centre - link_centre;
  dir = dir.norm() > 1e-6 ? Eigen::Vector3d(dir.normalized()) : Eigen::Vector3d(Eigen::Vector3d::UnitX());
  Eigen::Index axis = 0;
  dir.cwiseAbs().minCoeff(&axis);
  Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
  a = (a - a.dot(dir) * dir).normalized();
  return (dir + 0.9 * a + 0.6 * dir.cross(a)).normalized();
}

// The longest axis of the link's bounds, unless nearly along the view.
Eigen::Vector3d panel_up(const Eigen::AlignedBox3d& link_box, const Eigen::Vector3d& view) {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (!link_box.isEmpty()) {
    Eigen::Index axis = 2;
    link_box.sizes().maxCoeff(&axis);
    up = Eigen::Vector3d::Unit(axis);
  }
  if (std::abs(up.dot(view)) > 0.9) up = std::abs(view.z()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  return up;
}

// R_WL taking view_L to world -y (the eye's side of the grid) and up_L to +z.
Eigen::Matrix3d panel_rotation(const Eigen::Vector3d& view_L, const Eigen::Vector3d& up_L) {
  const Eigen::Vector3d b1 = view_L.normalized();
  const Eigen::Vector3d b3 = (up_L - up_L.dot(b1) * b1).normalized();
  Eigen::Matrix3d B, C;
  B << b1, b3.cross(b1), b3;
  const Eigen::Vector3d c1 = -Eigen::Vector3d::UnitY(), c3 = Eigen::Vector3d::UnitZ();
  C << c1, c3.cross(c1), c3;
  return C * B.transpose();
}

int hand_link_of(const GraspModel& model, const HandModel* hand, int model_link) {
  if (!hand || model_link < 0 || model_link >= static_cast<int>(model.link_names.size())) return -1;
  return hand->link_index(model.link_names[static_cast<std::size_t>(model_link)]);
}

std::string link_name(const GraspModel& model, int link) {
  return link >= 0 && link < static_cast<int>(model.link_names.size()) ? model.link_names[static_cast<std::size_t>(link)]
                                                                        : "link " + std::to_string(link);
}

Panel make_panel(const GraspModel& model, const HandModel* hand, int l, const ClusterStyle& style) {
  const ContactPrototype& proto = model.prototypes[static_cast<std::size_t>(l)];
  Panel panel;
  panel.cluster = l;
  const int n_models = static_cast<int>(model.contact_models.size());
  if (proto.exemplar >= 0 && proto.exemplar < n_models)
    panel.link = model.contact_models[static_cast<std::size_t>(proto.exemplar)].link;
  const int hl = hand_link_of(model, hand, panel.link);
  Eigen::AlignedBox3d link_box;
  if (hl >= 0) {
    Node link = make_link_node(*hand, hl, Pose::Identity(), link_color(hl), style.link_opacity, "link");
    Scene s;
    s.root.add_child(link);
    link_box = scene_bounds(s);
    panel.content.add_child(std::move(link));
  }
  PointSet members, exemplar;
  members.size = style.member_point_size;
  members.color = style.member_color;
  exemplar.size = style.exemplar_point_size;
  exemplar.color = style.exemplar_color;
  for (int k : proto.members) {
    if (k < 0 || k >= n_models) continue;
    const auto& p = model.contact_models[static_cast<std::size_t>(k)].patch.p_L;
    auto& into = k == proto.exemplar ? exemplar.positions : members.positions;
    into.insert(into.end(), p.begin(), p.end());
  }
  if (proto.exemplar >= 0 && proto.exemplar < n_models && exemplar.positions.empty()) {
    const auto& p = model.contact_models[static_cast<std::size_t>(proto.exemplar)].patch.p_L;
    exemplar.positions = p;
  }
  Eigen::AlignedBox3d patch_box;
  extend_box(patch_box, members.positions);
  extend_box(patch_box, exemplar.positions);
  panel.content.add_child(Node("members")).add(std::move(members));
  Node& ex = panel.content.add_child(Node("exemplar"));
  ex.add(std::move(exemplar));
  panel.box_L = link_box;
  panel.box_L.extend(patch_box);
  if (panel.box_L.isEmpty()) panel.box_L = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.01), Eigen::Vector3d::Constant(0.01));
  const Eigen::Vector3d link_centre = link_box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(link_box.center());
  const Eigen::Vector3d patch_centre = patch_box.isEmpty() ? link_centre : patch_box.center();
  panel.view_L = panel_view(link_centre, patch_centre);
  panel.up_L = panel_up(link_box, panel.view_L);
  // A millimetre towards the eye: where a member's kernel coincides with the
  // exemplar's, the black one wins the depth test inside the red rim.
  panel.content.find("exemplar")->X_PN = make_pose(Eigen::Vector3d(0.001 * panel.view_L), Eigen::Quaterniond::Identity());
  return panel;
}

TextLabel panel_label(const Eigen::Vector3d& at, const std::string& text, int line, int pixel_height) {
  TextLabel label;
  label.position = at;
  label.text = text;
  label.anchor = TextAnchor::kCenter;
  label.pixel_height = pixel_height;
  label.offset_x = 0;
  label.offset_y = -line * (pixel_height + 3);
  return label;
}

std::string member_text(const GraspModel& model, const ContactPrototype& proto) {
  (void)model;
  return std::to_string(proto.members.size()) + (proto.members.size() == 1 ? " member" : " members");
}

std::string exemplar_text(const GraspModel& model, const ContactPrototype& proto) {
  if (proto.exemplar < 0 || proto.exemplar >= static_cast<int>(model.contact_models.size())) return "";
  const ContactModel& e = model.contact_models[static_cast<std::size_t>(proto.exemplar)];
  return "ex. g" + std::to_string(e.grasp) + (e.view >= 0 ? " v" + std::to_string(e.view) : "");
}

}  // namespace

Picture make_clusters_picture(const GraspModel& model, const HandModel* hand, const std::vector<int>& clusters_in,
                              const ClusterStyle& style) {
  const int n_proto = static_cast<int>(model.prototypes.size());
  std::vector<int> clusters = clusters_in;
  if (clusters.empty())
    for (int l = 0; l < n_proto; ++l) clusters.push_back(l);
  for (int l : clusters)
    if (l < 0 || l >= n_proto)
      throw InputError("--cluster", std::to_string(l) + " is not a cluster of the model (it has " +
                                        std::to_string(n_proto) + ", numbered from 0)");
  std::vector<Panel> panels;
  double diameter = 0.0;
  for (int l : clusters) {
    panels.push_back(make_panel(model, hand, l, style));
    const Eigen::Matrix3d R = panel_rotation(panels.back().view_L, panels.back().up_L);
    // The panel's extent as the eye sees it: the rotated box's diagonal.
    diameter = std::max(diameter, (R * panels.back().box_L.sizes()).norm());
    diameter = std::max(diameter, panels.back().box_L.sizes().norm());
  }
  const int n = static_cast<int>(panels.size());
  const int cols = style.max_columns > 0
                       ? std::min(style.max_columns, n)
                       : std::max(1, std::min(n, static_cast<int>(std::lround(std::sqrt(0.75 * n)))));
  // Wide, short cells: a label line is wider than the kernels it names.
  const double pitch_z = style.spacing * style.label_room * diameter;
  // Members far from their exemplar (core/learning/cluster_report.h, as `model info --clusters`).
  const std::vector<ClusterSummary> report = cluster_report(model);
  const double pitch_x = style.cell_aspect * pitch_z;
  Picture pic;
  for (int i = 0; i < n; ++i) {
    Panel& p = panels[static_cast<std::size_t>(i)];
    const ContactPrototype& proto = model.prototypes[static_cast<std::size_t>(p.cluster)];
    const Eigen::Vector3d offset((i % cols) * pitch_x, 0.0, -(i / cols) * pitch_z);
    Node cell("cluster_" + std::to_string(p.cluster), make_pose(offset, Eigen::Quaterniond::Identity()));
    const Eigen::Matrix3d R = panel_rotation(p.view_L, p.up_L);
    // The kernels in the cell's lower part, under its three label lines.
    p.content.X_PN = make_pose(Eigen::Vector3d(-(R * p.box_L.center()) - Eigen::Vector3d(0, 0, 0.22 * pitch_z)),
                               Eigen::Quaterniond(R));
    cell.add_child(std::move(p.content));
    Node& label = cell.add_child(Node("label", Pose::Identity(), "labels"));
    const Eigen::Vector3d top(0.0, 0.0, 0.5 * pitch_z);  // three lines down from the cell's top
    const int h = style.label_pixel_height;
    int far = 0;
    for (const ClusterSummary& c : report)
      if (c.prototype == p.cluster) far = c.outliers;
    label.add(panel_label(top, "C" + std::to_string(p.cluster) + ": " + member_text(model, proto) +
                                   (far > 0 ? ", " + std::to_string(far) + " far" : ""), 0, h));
    label.add(panel_label(top, link_name(model, p.link), 1, h));
    label.add(panel_label(top, exemplar_text(model, proto), 2, h));
    pic.scene.root.add_child(std::move(cell));
    pic.focus.extend(offset + Eigen::Vector3d(-0.5 * pitch_x, -0.5 * diameter, -0.5 * pitch_z));
    pic.focus.extend(offset + Eigen::Vector3d(0.5 * pitch_x, 0.5 * diameter, 0.5 * pitch_z));
  }
  pic.legend.push_back({std::to_string(model.contact_models.size()) + " contact models in " +
                        std::to_string(n_proto) + " clusters" + (n < n_proto ? " (" + std::to_string(n) + " shown)" : "")});
  pic.legend.push_back(key_line("exemplar's kernels, in the link frame", style.exemplar_color));
  pic.legend.push_back(key_line("members' kernels", style.member_color));
  pic.legend.push_back({"ex. gN vM: the exemplar's grasp and view"});
  pic.legend.push_back({"N far: members half the distance cap or more"});
  pic.legend.push_back({"  from the exemplar (model info --clusters)"});
  pic.fit.view_direction = -Eigen::Vector3d::UnitY();
  pic.fit.up = Eigen::Vector3d::UnitZ();
  pic.fit.vertical_fov_deg = 20.0;  // nearly orthographic: panels side by side look alike
  pic.fit.margin = 1.0;
  return pic;
}

}  // namespace gengrasp::render
