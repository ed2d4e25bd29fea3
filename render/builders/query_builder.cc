#include "render/builders/query_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/cloud/view_description.h"
#include "core/common/error.h"
#include "core/density/object_view_model.h"
#include "core/inference/surface_lookup.h"
#include "render/builders/demo_builder.h"
#include "render/scene/arrow.h"
#include "render/scene/point_set.h"

namespace gengrasp::render {

PlanParams query_picture_params() {
  PlanParams p;
  p.query.kernels = 2000;
  p.threads = 2;
  return p;
}

std::vector<QueryDensity> compute_query_densities(const GraspModel& model, const PointCloud& view,
                                                  const PlanParams& params) {
  // The sequence of plan_grasps, steps 1 and 2.
  DescribedView described =
      describe_view(view, params.prep, params.features, model.variant.descriptor, params.seed, params.threads);
  SurfaceFeatures& features = described.features;
  require_query_features(features, view);
  const SurfaceLookup lookup(features, params.distance, params.query.lookup);
  const ObjectViewModel test = build_object_view_model(std::move(features));
  return build_query_densities(model, test, lookup, params);
}

int query_prototype(const GraspModel& model, int link, int grasp_view,
                    const std::vector<QueryDensity>& densities) {
  const int n_gv = static_cast<int>(model.grasp_views.size());
  auto prototype_in = [&](const GraspView& gv) {
    for (std::size_t k = 0; k < gv.links.size(); ++k)
      if (gv.links[k] == link) return gv.prototypes[k];
    return -1;
  };
  const std::string name = link >= 0 && link < static_cast<int>(model.link_names.size())
                               ? model.link_names[static_cast<std::size_t>(link)] : std::to_string(link);
  if (grasp_view >= 0) {
    if (grasp_view >= n_gv)
      throw InputError("--grasp-view", std::to_string(grasp_view) + " is not a grasp view of the model (it has " +
                                           std::to_string(n_gv) + ", numbered from 0)");
    const int l = prototype_in(model.grasp_views[static_cast<std::size_t>(grasp_view)]);
    if (l < 0) throw InputError("--grasp-view", "grasp view " + std::to_string(grasp_view) + " has no contact model of link " + name);
    return l;
  }
  int first = -1;
  for (const GraspView& gv : model.grasp_views) {
    const int l = prototype_in(gv);
    if (l < 0) continue;
    if (first < 0) first = l;
    if (l < static_cast<int>(densities.size()) && !densities[static_cast<std::size_t>(l)].empty()) return l;
  }
  if (first < 0) throw InputError("--link", "link " + name + " has no contact model in any grasp view of the model");
  return first;
}

namespace {

// The centroid of the prototype's surface kernels, in the link frame: where the link touches.
Eigen::Vector3d contact_direction(const ContactPrototype& proto) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : proto.patch.p_L) c += p.cast<double>();
  if (!proto.patch.p_L.empty()) c /= static_cast<double>(proto.patch.p_L.size());
  return c.norm() > 1e-6 ? Eigen::Vector3d(c.normalized()) : Eigen::Vector3d(Eigen::Vector3d::UnitX());
}

}  // namespace

Picture make_query_picture(const GraspModel& model, const HandModel& hand, int hand_link, const PointCloud& view,
                           const QueryDensity& qd, int grasp_view, const QueryStyle& style) {
  Picture pic;
  pic.fit = view_fit(view);
  pic.scene.root.add_child(Node("cloud", Pose::Identity(), "cloud")).add(grey_cloud(view.points, pic.fit.up, 3.0f));

  const KernelDensity& d = qd.density;
  const ContactPrototype* proto = qd.prototype >= 0 && qd.prototype < static_cast<int>(model.prototypes.size())
                                      ? &model.prototypes[static_cast<std::size_t>(qd.prototype)] : nullptr;
  const Eigen::Vector3d a_L = proto ? contact_direction(*proto) : Eigen::Vector3d(Eigen::Vector3d::UnitX());
  // Lightest first, so the heaviest kernels are drawn last where arrows overlap.
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d.weight(a) < d.weight(b); });
  // Colour by rank: weights span many decades, and ranks spread the colours evenly.
  Node& kernels = pic.scene.root.add_child(Node("kernels", Pose::Identity(), "kernels"));
  const double last = order.size() > 1 ? static_cast<double>(order.size() - 1) : 1.0;
  for (std::size_t r = 0; r < order.size(); ++r) {
    const std::size_t i = order[r];
    const double t = static_cast<double>(r) / last;
    Arrow arrow;
    arrow.tail = d.position(i);
    arrow.head = arrow.tail + d.orientation(i) * a_L * style.arrow_length;
    arrow.color = colormap(t);
    arrow.shaft_radius = style.shaft_radius;
    arrow.head_length_ratio = 5.0;
    kernels.add(arrow);
    pic.focus.extend(arrow.tail);
    pic.focus.extend(arrow.head);
  }
  if (!pic.focus.isEmpty()) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.005);
    pic.focus = Eigen::AlignedBox3d(pic.focus.min() - pad, pic.focus.max() + pad);
  }
  const std::string link_name = hand.link(hand_link).name;
  if (!order.empty()) {
    const std::size_t best = order.back();
    const Pose X_WL = make_pose(d.position(best), d.orientation(best));
    pic.scene.root.add_child(make_link_node(hand, hand_link, X_WL, link_color(hand_link), style.link_opacity, "best_link"));
  }
  pic.legend.push_back({"query density: " + link_name + ", proto " + std::to_string(qd.prototype) +
                        (grasp_view >= 0 ? ", gv " + std::to_string(grasp_view) : "")});
  pic.legend.push_back({std::to_string(d.size()) + " link poses, arrow: to contact"});
  if (!order.empty()) {
    auto w_text = [&](std::size_t r) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2e", d.weight(order[r]));
      return std::string(buf);
    };
    pic.legend.push_back(key_line("heaviest: w = " + w_text(order.size() - 1), colormap(1.0)));
    pic.legend.push_back(key_line("median:   w = " + w_text(order.size() / 2), colormap(0.5)));
    pic.legend.push_back(key_line("lightest: w = " + w_text(0), colormap(0.0)));
  }
  if (!order.empty()) pic.legend.push_back(key_line(link_name + " at the heaviest", link_color(hand_link)));
  if (d.empty()) pic.legend.push_back({"(empty: no kernel matched this view)", colors::kRed});
  pic.fit.margin = 1.0;
  return pic;
}

}  // namespace gengrasp::render
