#include "render/builders/test_scenes.h"

#include <cmath>

#include "render/scene/primitives.h"

namespace gengrasp::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

Pose pose_at(double x, double y, double z, double yaw = 0.0) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

Node grid_node(double half_extent, double step) {
  LineSet grid;
  grid.color = {0.72f, 0.72f, 0.72f};
  grid.width = 1.0f;
  const int n = static_cast<int>(std::lround(half_extent / step));
  for (int i = -n; i <= n; ++i) {
    const float t = static_cast<float>(i * step), h = static_cast<float>(half_extent);
    grid.add_segment({t, -h, 0.0f}, {t, h, 0.0f});
    grid.add_segment({-h, t, 0.0f}, {h, t, 0.0f});
  }
  Node node("grid", Pose::Identity(), "grid");
  node.add(std::move(grid));
  return node;
}

PointSet ring_points() {
  PointSet ring;
  const int n = 48;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    ring.positions.emplace_back(static_cast<float>(0.2 * std::cos(a)),
                                static_cast<float>(0.2 * std::sin(a)),
                                static_cast<float>(0.02 + 0.06 * i / n));
    ring.colors.push_back(colormap(static_cast<double>(i) / (n - 1)));
    ring.sizes.push_back(3.0f + 4.0f * static_cast<float>(i) / (n - 1));
  }
  return ring;
}

}  // namespace

Scene make_test_scene() {
  Scene scene;
  Node& root = scene.root;
  root.add_child(grid_node(0.25, 0.05));
  root.add_child(Node("world_frame")).add(CoordinateFrame{0.1});
  root.add_child(Node("box", pose_at(0.08, -0.09, 0.05, kPi / 6)))
      .add(make_box({0.1, 0.07, 0.1}, colors::kBlue));
  root.add_child(Node("sphere", pose_at(-0.09, 0.08, 0.06))).add(make_sphere(0.06, colors::kRed));
  Pose X_WC = pose_at(0.1, 0.12, 0.035);
  X_WC.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  root.add_child(Node("capsule", X_WC)).add(make_capsule(0.03, 0.08, colors::kGreen));
  Arrow arrow;
  arrow.tail = {-0.12, -0.1, 0.02};
  arrow.head = {-0.05, -0.12, 0.16};
  root.add_child(Node("arrow")).add(arrow);
  root.add_child(Node("points", Pose::Identity(), "points")).add(ring_points());
  TextLabel label;
  label.position = {0.08, -0.09, 0.11};
  label.text = "box 0.10 m";
  label.pixel_height = 14;
  root.add_child(Node("label")).add(label);
  return scene;
}

Scene make_translucency_scene() {
  Scene scene;
  Node& root = scene.root;
  root.add_child(Node("back_box", pose_at(-0.06, -0.04, 0.06, 0.3)))
      .add(make_box({0.12, 0.12, 0.12}, colors::kRed));
  DisplayMesh sphere = make_sphere(0.07, colors::kBlue);
  sphere.opacity = 0.4f;
  root.add_child(Node("glass_sphere", pose_at(0.05, 0.02, 0.07))).add(sphere);
  DisplayMesh slab = make_box({0.3, 0.02, 0.1}, colors::kGreen);
  slab.opacity = 0.5f;
  root.add_child(Node("slab", pose_at(0.0, 0.12, 0.05))).add(slab);
  TextLabel label;
  label.position = {0.05, 0.02, 0.15};
  label.text = "opacity 0.4";
  label.anchor = TextAnchor::kCenter;
  root.add_child(Node("label")).add(label);
  return scene;
}

Camera test_scene_camera(int width, int height) {
  Camera c;
  c.from = {0.55, 0.42, 0.38};
  c.at = {0.0, 0.0, 0.04};
  c.vertical_fov_deg = 38.0;
  c.width = width;
  c.height = height;
  return c;
}

}  // namespace gengrasp::render
