// A small synthetic world for learning tests: a two-finger gripper closing on
// a 6 cm cube, seen from two sides, in two demonstrated grasps (the second
// rotated 90 degrees about z).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/cloud/features.h"
#include "core/cloud/point_cloud.h"
#include "core/common/atomic_file.h"
#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "core/learning/demonstration.h"
#include "core/learning/learner.h"

namespace gengrasp::testing {

inline std::string gripper_urdf_path() {
  const auto dir = std::filesystem::temp_directory_path() / "gg_learning_fixture";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "gripper.urdf").string();
  write_file_atomic(path, R"(<robot name="gripper">
  <link name="palm"><collision><geometry><box size="0.08 0.04 0.02"/></geometry></collision></link>
  <link name="finger_a"><collision><origin xyz="0 0 -0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <link name="finger_b"><collision><origin xyz="0 0 -0.03"/><geometry><box size="0.01 0.02 0.06"/></geometry></collision></link>
  <joint name="ja" type="prismatic"><parent link="palm"/><child link="finger_a"/>
    <origin xyz="0.045 0 -0.01"/><axis xyz="-1 0 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
  <joint name="jb" type="prismatic"><parent link="palm"/><child link="finger_b"/>
    <origin xyz="-0.045 0 -0.01"/><axis xyz="1 0 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
</robot>)");
  return path;
}

// Points on the faces of the cube [-0.03, 0.03]^2 x [0, 0.06] visible from `camera`.
inline PointCloud cube_view(const Eigen::Vector3d& camera, double spacing = 0.003) {
  PointCloud c;
  const double h = 0.03;
  const int n = static_cast<int>(std::round(2 * h / spacing));
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double sign = face % 2 ? 1.0 : -1.0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normal[axis] = sign;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        Eigen::Vector3d p;
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        p[axis] = sign * h;
        p[a1] = -h + i * spacing;
        p[a2] = -h + j * spacing;
        p.z() += h;  // the cube stands on z = 0
        if (normal.dot(camera - p) <= 0) continue;
        c.points.push_back(p.cast<float>());
      }
  }
  make_unorganised(c);
  c.X_WC = look_at(camera, Eigen::Vector3d(0, 0, 0.03));
  return c;
}

// The cube's view with the table top around it (z = 0, 30 cm square), for planning tests.
inline PointCloud cube_on_table_view(const Eigen::Vector3d& camera, double spacing = 0.003) {
  PointCloud c = cube_view(camera, spacing);
  for (double x = -0.15; x <= 0.15; x += spacing)
    for (double y = -0.15; y <= 0.15; y += spacing)
      if (std::abs(x) > 0.031 || std::abs(y) > 0.031) c.points.push_back(Eigen::Vector3f(float(x), float(y), 0.0f));
  make_unorganised(c);
  return c;
}

struct LearningWorld {
  HandModel hand;
  std::vector<Demonstration> demos;
  std::vector<std::vector<LearnedView>> views;
};

// Grasp g = 0: fingers on the +-x faces; g = 1: rotated 90 degrees about z.
inline LearningWorld make_learning_world(int num_grasps = 2) {
  LearningWorld w;
  w.hand = load_hand(gripper_urdf_path());
  const std::vector<Eigen::Vector3d> cameras = {{0.4, 0.3, 0.4}, {-0.4, -0.3, 0.4}};
  for (int g = 0; g < num_grasps; ++g) {
    Demonstration d;
    d.name = "cube-" + std::to_string(g);
    d.hand_urdf = w.hand.source_path();
    const double yaw = g * M_PI / 2;
    Waypoint approach, grasp;
    approach.X_WH = make_pose(Eigen::Vector3d(0, 0, 0.12),
                              Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    approach.joints = {{"ja", 0.0}, {"jb", 0.0}};
    grasp.X_WH = make_pose(Eigen::Vector3d(0, 0, 0.07),
                           Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    grasp.joints = {{"ja", 0.01}, {"jb", 0.01}};  // fingers at x = +-0.035: touching the faces
    d.trajectory = {approach, grasp};
    d.approach_index = 0;
    w.demos.push_back(d);
    std::vector<LearnedView> vs;
    for (const auto& cam : cameras) {
      LearnedView v;
      v.camera = cam;
      v.features = compute_features(cube_view(cam), cam, {});
      vs.push_back(std::move(v));
    }
    w.views.push_back(std::move(vs));
  }
  return w;
}

// Parameters for the two-finger world: only three links, so views are kept
// with more than one kept model (the paper's zeta = 3 assumes a 20-link hand).
inline LearnParams gripper_params(const std::string& variant = "A4") {
  LearnParams p;
  p.variant = variant_preset(variant);
  p.selection.zeta = 1;
  p.threads = 2;
  return p;
}

}  // namespace gengrasp::testing
