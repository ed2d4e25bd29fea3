#include "render/builders/cloud_builder.h"

#include <algorithm>
#include <cmath>

#include "core/cloud/plane_fit.h"
#include "core/common/random.h"
#include "render/scene/color.h"
#include "render/scene/point_set.h"

namespace gengrasp::render {
namespace {

// The value at fraction f of the sorted heights (nearest rank).
double percentile(std::vector<double> h, double f) {
  if (h.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::clamp(f, 0.0, 1.0) * static_cast<double>(h.size() - 1));
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k), h.end());
  return h[k];
}

}  // namespace

CloudView natural_view(const PointCloud& cloud) {
  CloudView v;
  const PointCloud finite = finite_points(cloud);
  if (finite.points.empty()) return v;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : finite.points) centre += p.cast<double>();
  centre /= static_cast<double>(finite.points.size());
  const Eigen::Vector3d to_sensor = cloud.viewpoint() - centre;

  const bool raw = cloud.X_WC.isApprox(Pose::Identity());
  v.up = raw ? Eigen::Vector3d(-Eigen::Vector3d::UnitY()) : Eigen::Vector3d(Eigen::Vector3d::UnitZ());
  Rng rng(7);  // fixed seed: the same cloud always gets the same view
  const PlaneFit plane = fit_plane_ransac(finite.points, PlaneFitParams{}, rng);
  if (plane.found && plane.inliers.size() * 5 >= finite.points.size()) {
    v.up = plane.coefficients.head<3>().normalized();
    if (plane.signed_distance(cloud.viewpoint()) < 0) v.up = -v.up;
  }
  if (to_sensor.norm() > 1e-6) v.view_direction = (to_sensor.normalized() + 0.35 * v.up).normalized();
  return v;
}

Node make_cloud_node(const std::vector<Eigen::Vector3f>& p_W, const Eigen::Vector3d& up,
                     const CloudStyle& style, const std::string& name) {
  PointSet points;
  points.size = style.point_size;
  points.color = style.color;
  const Eigen::Vector3f u = up.normalized().cast<float>();
  std::vector<double> heights;
  for (const auto& p : p_W) {
    if (!is_finite_point(p)) continue;
    points.positions.push_back(p);
    heights.push_back(static_cast<double>(u.dot(p)));
  }
  if (style.colour_by_height && !heights.empty()) {
    const double lo = percentile(heights, style.low_percentile);
    const double hi = percentile(heights, style.high_percentile);
    const double range = hi - lo > 1e-9 ? hi - lo : 1.0;
    points.colors.reserve(heights.size());
    for (double h : heights) points.colors.push_back(colormap((h - lo) / range));
  }
  Node node(name, Pose::Identity(), style.layer);
  node.add(std::move(points));
  return node;
}

Node make_cloud_node(const PointCloud& cloud, const CloudStyle& style, const std::string& name) {
  if (!style.file_colours || !cloud.has_colors()) return make_cloud_node(cloud.points, natural_view(cloud).up, style, name);
  PointSet points;
  points.size = style.point_size;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!is_finite_point(cloud.points[i])) continue;
    points.positions.push_back(cloud.points[i]);
    const auto& c = cloud.colors[i];
    points.colors.push_back(Color{c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f});
  }
  Node node(name, Pose::Identity(), style.layer);
  node.add(std::move(points));
  return node;
}

}  // namespace gengrasp::render
