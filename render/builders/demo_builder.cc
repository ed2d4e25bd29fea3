#include "render/builders/demo_builder.h"

#include <algorithm>
#include <cmath>

#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "core/hand/link_surface.h"
#include "core/learning/learner.h"
#include "render/builders/cloud_builder.h"
#include "render/builders/hand_builder.h"
#include "render/scene/draw_list.h"
#include "render/scene/point_set.h"

namespace gengrasp::render {

DemoInputs load_demo_inputs(const std::string& demo_path, int view) {
  DemoInputs in;
  in.demo = load_demonstration(demo_path);
  const std::string where = in.demo.folder + "/demonstration.json";
  if (in.demo.trajectory.empty()) throw InputError(where, "has no trajectory waypoint");
  const int n_views = static_cast<int>(in.demo.views.size());
  if (view < 0 || view >= n_views)
    throw InputError("--view", std::to_string(view) + " is not a view of " + where + " (it has " +
                                   std::to_string(n_views) + ")");
  HandLoadOptions opts;
  opts.wrist_link = in.demo.wrist_link;
  in.hand = load_hand(in.demo.hand_urdf, opts);
  const DemonstrationView& v = in.demo.views[static_cast<std::size_t>(view)];
  CloudLoadOptions co;
  if (v.X_WC) co.X_WC = *v.X_WC;
  in.cloud = load_cloud(v.cloud_path, co);
  in.view = view;
  in.q = joint_vector(in.hand, in.demo.grasp().joints, where);
  in.ws = make_workspace(in.hand);
  forward_kinematics(in.hand, in.demo.grasp().X_WH, in.q, in.ws);
  return in;
}

int find_link(const HandModel& hand, const std::string& name, const std::string& what) {
  const int i = hand.link_index(name);
  if (i >= 0) return i;
  std::string names;
  for (const HandLink& l : hand.links()) names += (names.empty() ? "" : ", ") + l.name;
  throw InputError(what, "'" + name + "' is not a link of hand '" + hand.name() + "' (links: " + names + ")");
}

FitCameraParams view_fit(const PointCloud& cloud) {
  FitCameraParams fit;
  if (cloud.X_WC.isApprox(Pose::Identity())) {
    const CloudView v = natural_view(cloud);
    fit.up = v.up;
    fit.view_direction = v.view_direction;
    return fit;
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : cloud.points)
    if (is_finite_point(p)) {
      centre += p.cast<double>();
      ++n;
    }
  if (n > 0) centre /= n;
  Eigen::Vector3d to_sensor = cloud.viewpoint() - centre;
  to_sensor.z() = std::max(0.0, to_sensor.z());  // never from below the table
  fit.up = Eigen::Vector3d::UnitZ();
  if (to_sensor.norm() > 1e-6) fit.view_direction = (to_sensor.normalized() + 0.35 * fit.up).normalized();
  return fit;
}

std::vector<double> field_weights(const HandModel& hand, const HandWorkspace& ws, int link,
                                  const PointCloud& cloud, const ReceptiveFieldParams& field) {
  std::vector<double> w(cloud.points.size(), 0.0);
  const LinkSurface& surface = hand.surface(link);
  if (surface.empty()) return w;
  const Pose& X_WL = ws.X_WL[static_cast<std::size_t>(link)];
  const Pose X_LW = X_WL.inverse();
  const double reach = surface.sphere_radius() + field.delta;
  for (std::size_t j = 0; j < cloud.points.size(); ++j) {
    const Eigen::Vector3f& p = cloud.points[j];
    if (!is_finite_point(p)) continue;
    const Eigen::Vector3d p_W = p.cast<double>();
    if ((X_LW * p_W - surface.sphere_center()).norm() > reach) continue;  // cheap rejection
    w[j] = receptive_field_weight(surface, X_WL, p_W, field);
  }
  return w;
}

namespace {

struct Contacts {
  std::vector<int> owner;             // per point: the link weighing it most, -1 for none
  std::vector<int> count;             // per link: points it weighs most
};

Contacts find_contacts(const DemoInputs& in, const ReceptiveFieldParams& field) {
  Contacts c;
  c.owner.assign(in.cloud.points.size(), -1);
  c.count.assign(static_cast<std::size_t>(in.hand.num_links()), 0);
  std::vector<double> best(in.cloud.points.size(), 0.0);
  for (int i = 0; i < in.hand.num_links(); ++i) {
    const std::vector<double> w = field_weights(in.hand, in.ws, i, in.cloud, field);
    for (std::size_t j = 0; j < w.size(); ++j)
      if (w[j] > best[j]) best[j] = w[j], c.owner[j] = i;
  }
  for (int o : c.owner)
    if (o >= 0) ++c.count[static_cast<std::size_t>(o)];
  return c;
}

void recolour(Node& node, const Color& color) {
  for (Geometry& g : node.geometry)
    if (auto* m = std::get_if<DisplayMesh>(&g)) m->color = color;
}

std::string view_title(const DemoInputs& in) {
  return "'" + in.demo.name + "', view " + std::to_string(in.view);
}

}  // namespace

Picture make_demo_picture(const DemoInputs& in, const DemoStyle& style) {
  Picture pic;
  const Contacts contacts = find_contacts(in, style.field);
  std::vector<Eigen::Vector3f> rest;
  PointSet touched;
  touched.size = style.contact_point_size;
  for (std::size_t j = 0; j < in.cloud.points.size(); ++j) {
    const Eigen::Vector3f& p = in.cloud.points[j];
    if (!is_finite_point(p)) continue;
    if (contacts.owner[j] < 0) {
      rest.push_back(p);
    } else {
      touched.positions.push_back(p);
      touched.colors.push_back(link_color(contacts.owner[j]));
    }
  }
  pic.fit = view_fit(in.cloud);
  pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud")).add(grey_cloud(rest, pic.fit.up, style.point_size));
  pic.scene.root.add_child(Node("contacts", Pose::Identity(), "contacts")).add(std::move(touched));

  HandStyle hs;
  hs.color = {0.82f, 0.80f, 0.76f};
  hs.opacity = style.hand_opacity;
  Node hand = make_hand_node(in.hand, in.ws, in.demo.grasp().X_WH, hs);
  pic.legend.push_back({"demo " + view_title(in) + ", grasp"});
  int n_contact_links = 0;
  for (int i = 0; i < in.hand.num_links(); ++i) {
    const int n = contacts.count[static_cast<std::size_t>(i)];
    if (n == 0) continue;
    ++n_contact_links;
    recolour(hand.children[static_cast<std::size_t>(i)], link_color(i));
    pic.legend.push_back(key_line(in.hand.link(i).name + ": " + std::to_string(n) + " points",
                                  link_color(i)));
  }
  if (n_contact_links == 0) pic.legend.push_back({"no point within " + fixed(style.field.delta * 1000, 0) + " mm of a link"});
  pic.legend.push_back(key_line("farther than " + fixed(style.field.delta * 1000, 0) + " mm", kCloudGrey));
  pic.scene.root.add_child(std::move(hand));
  pic.fit.margin = 1.0;
  return pic;
}

Picture make_receptive_field_picture(const DemoInputs& in, const std::string& link_name,
                                     const DemoStyle& style) {
  const int link = find_link(in.hand, link_name, "--link");
  Picture pic;
  const std::vector<double> w = field_weights(in.hand, in.ws, link, in.cloud, style.field);
  // Inside the field F runs from exp(-lambda delta^2) (at delta) to 1 (on the surface).
  const double w_min = std::exp(-style.field.lambda * style.field.delta * style.field.delta);
  const double range = 1.0 - w_min > 1e-12 ? 1.0 - w_min : 1.0;
  std::vector<Eigen::Vector3f> rest;
  PointSet inside;
  inside.size = style.contact_point_size;
  for (std::size_t j = 0; j < in.cloud.points.size(); ++j) {
    const Eigen::Vector3f& p = in.cloud.points[j];
    if (!is_finite_point(p)) continue;
    if (w[j] > 0) {
      inside.positions.push_back(p);
      inside.colors.push_back(colormap((w[j] - w_min) / range));
      pic.focus.extend(p.cast<double>());
    } else {
      rest.push_back(p);
    }
  }
  const std::size_t n_inside = inside.positions.size();
  pic.fit = view_fit(in.cloud);
  pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud")).add(grey_cloud(rest, pic.fit.up, style.point_size));
  pic.scene.root.add_child(Node("field", Pose::Identity(), "field")).add(std::move(inside));
  Scene link_only;
  link_only.root.add_child(make_link_node(in.hand, link, in.ws.X_WL[static_cast<std::size_t>(link)],
                                          link_color(link), style.link_opacity, link_name));
  pic.focus.extend(scene_bounds(link_only));
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(3 * style.field.delta);
  pic.focus = Eigen::AlignedBox3d(pic.focus.min() - pad, pic.focus.max() + pad);
  pic.scene.root.add_child(std::move(link_only.root.children.front()));

  pic.legend.push_back({"field of " + link_name + " (" + view_title(in) + ")"});
  pic.legend.push_back({std::to_string(n_inside) + " points within " + fixed(style.field.delta * 1000, 0) +
                        " mm, lambda " + fixed(style.field.lambda, 0)});
  pic.legend.push_back(key_line("F = 1 (on the link)", colormap(1.0)));
  pic.legend.push_back(key_line("F = " + fixed(0.5 * (1.0 + w_min), 4), colormap(0.5)));
  pic.legend.push_back(key_line("F = " + fixed(w_min, 4) + " (at delta)", colormap(0.0)));
  pic.legend.push_back(key_line("F = 0 (outside)", kCloudGrey));
  pic.fit.margin = 1.0;
  return pic;
}

}  // namespace gengrasp::render
