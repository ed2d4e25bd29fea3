#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "../expect_error.h"
#include "../mujoco_warning_check.h"
#include "../sim/sim_test_util.h"
#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "hardware/camera/depth_camera.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/sim/objects/procedural_object.h"

using namespace gengrasp;
using namespace gengrasp::hardware;

namespace {

// A 0.1 x 0.1 x 0.2 box on a 1 m table, seen from 0.8 m straight above.
TriangleBvh box_on_table() {
  TriangleMesh world = transform_mesh(make_pose(0, 0, 0.1, 1, 0, 0, 0), make_box_mesh({0.1, 0.1, 0.2}));
  append_mesh(world, transform_mesh(make_pose(0, 0, -0.02, 1, 0, 0, 0), make_box_mesh({1, 1, 0.04})));
  return TriangleBvh(world);
}

Pose overhead(double height) {
  return look_at({0, 0, height}, {0, 0, 0}, Eigen::Vector3d::UnitY());
}

}  // namespace

TEST(DepthCamera, ExactDepthOfAKnownBox) {
  const TriangleBvh world = box_on_table();
  DepthNoise exact;
  exact.enabled = false;
  Rng rng(1);
  const DepthImage img = render_depth(world, overhead(0.8), DepthSensor{}, exact, rng);
  ASSERT_EQ(img.width, 640u);
  ASSERT_EQ(img.height, 480u);
  // Box top at 0.6 m under the image centre, table at 0.8 m near the border.
  EXPECT_NEAR(img.at(320, 240), 0.6, 1e-6);
  EXPECT_NEAR(img.at(20, 20), 0.8, 1e-6);
  // The box top spans 0.1 m at 0.6 m: 0.1 * 525 / 0.6 = 87.5 px.
  int top = 0;
  for (uint32_t u = 0; u < 640; ++u)
    if (std::abs(img.at(u, 240) - 0.6) < 1e-6) ++top;
  EXPECT_NEAR(top, 87.5, 1.5);
  // The table fills the view (0.8 m up, half-width 0.5 m): no missing pixels.
  int nan = 0;
  for (float z : img.depth) nan += !std::isfinite(z);
  EXPECT_EQ(nan, 0);
}

TEST(DepthCamera, AxialNoiseMatchesTheModel) {
  // A flat table at 0.7 m, no lateral jitter: the spread is the axial sigma
  // plus the disparity quantisation (step^2 / 12).
  TriangleMesh table = make_box_mesh({4, 4, 0.04});
  const TriangleBvh world(transform_mesh(make_pose(0, 0, -0.02, 1, 0, 0, 0), table));
  DepthNoise noise;
  noise.lateral_sigma = 0.0;
  Rng rng(11);
  const DepthImage img = render_depth(world, overhead(0.7), DepthSensor{}, noise, rng);
  double s = 0, s2 = 0;
  int n = 0;
  for (float z : img.depth) {
    ASSERT_TRUE(std::isfinite(z));
    s += z, s2 += double(z) * z, ++n;
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  const double sigma = axial_sigma(noise, 0.7);
  EXPECT_NEAR(sigma, 0.0012 + 0.0019 * 0.09, 1e-12);
  const double step = 0.7 * 0.7 / (525 * 0.075) * 0.125;  // depth step of one disparity step
  const double expected = std::sqrt(sigma * sigma + step * step / 12);
  EXPECT_NEAR(mean, 0.7, 2e-4);
  EXPECT_NEAR(sd, expected, 0.08 * expected);
}

TEST(DepthCamera, GrazingSurfacesReturnNothing) {
  // Seen 80 degrees from its normal the table is dropped; at 60 it is kept.
  TriangleMesh table = make_box_mesh({20, 20, 0.04});
  const TriangleBvh world(transform_mesh(make_pose(0, 0, -0.02, 1, 0, 0, 0), table));
  Rng rng(2);
  auto centre_depth = [&](double angle_deg) {
    const double a = angle_deg * M_PI / 180;
    const Eigen::Vector3d target(0, 0, 0), from(0.8 * std::sin(a), 0, 0.8 * std::cos(a));
    const DepthImage img = render_depth(world, look_at(from, target), DepthSensor{}, DepthNoise{}, rng);
    return img.at(320, 240);
  };
  EXPECT_FALSE(std::isfinite(centre_depth(80)));
  EXPECT_TRUE(std::isfinite(centre_depth(60)));
}

TEST(DepthCamera, SameSeedSameImage) {
  const TriangleBvh world = box_on_table();
  Rng a(5), b(5), c(6);
  const DepthImage ia = render_depth(world, overhead(0.8), DepthSensor{}, DepthNoise{}, a);
  const DepthImage ib = render_depth(world, overhead(0.8), DepthSensor{}, DepthNoise{}, b);
  const DepthImage ic = render_depth(world, overhead(0.8), DepthSensor{}, DepthNoise{}, c);
  ASSERT_EQ(ia.depth.size(), ib.depth.size());
  EXPECT_EQ(0, std::memcmp(ia.depth.data(), ib.depth.data(), ia.depth.size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(ia.depth.data(), ic.depth.data(), ia.depth.size() * sizeof(float)));
}

TEST(SimCapture, CloudOfABoxHasItsSizeAndSitsWhereItIs) {
  const sim::Scene scene = sim::parse_scene(
      R"({"object": {"procedural": "box", "params": {"size_x": 0.08, "size_y": 0.12, "size_z": 0.18}},
          "pose": {"p": [0.05, 0.02, 0.0]},
          "camera": {"look_from": [0.45, 0.35, 0.55], "look_at": [0.05, 0.02, 0.09]}, "seed": 3})",
      "box.json", "/tmp");
  const auto t0 = std::chrono::steady_clock::now();
  const Capture c = capture_scene(scene, 0);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("capture_s", std::to_string(secs));
  ASSERT_EQ(c.cloud.width, 640u);
  ASSERT_EQ(c.cloud.height, 480u);
  EXPECT_NEAR((c.cloud.X_WC.translation() - Eigen::Vector3d(0.45, 0.35, 0.55)).norm(), 0, 1e-9);
  // Points above the table belong to the box: their extent is the box's.
  Eigen::AlignedBox3d b;
  int n = 0, table = 0;
  for (const auto& p : c.cloud.points) {
    if (!is_finite_point(p)) continue;
    if (p.z() > 0.01) {
      b.extend(p.cast<double>());
      ++n;
    } else if (std::abs(p.z()) < 0.006) {
      ++table;
    }
  }
  ASSERT_GT(n, 3000);
  EXPECT_GT(table, 50000);
  EXPECT_NEAR(b.max().z(), 0.18, 0.006);
  EXPECT_NEAR(b.min().x(), 0.05 - 0.04, 0.008);
  EXPECT_NEAR(b.max().x(), 0.05 + 0.04, 0.008);
  EXPECT_NEAR(b.min().y(), 0.02 - 0.06, 0.008);
  EXPECT_NEAR(b.max().y(), 0.02 + 0.06, 0.008);
}

TEST(SimCapture, DeterministicAndCameraIndexChecked) {
  const sim::Scene scene = sim::load_scene(sim::test::source_dir() + "/assets/scenes/mug_upright.json");
  const Capture a = capture_scene(scene, 0), b = capture_scene(scene, 0);
  EXPECT_EQ(0, std::memcmp(a.image.depth.data(), b.image.depth.data(), a.image.depth.size() * sizeof(float)));
  EXPECT_THROW_MESSAGE(capture_scene(scene, 1), InputError, "has no camera 1");
  // Written and read back as PCD, with the camera pose as VIEWPOINT.
  const std::string dir = sim::test::temp_dir("capture_pcd");
  save_pcd(dir + "/view.pcd", a.cloud);
  const PointCloud back = load_cloud(dir + "/view.pcd");
  EXPECT_EQ(back.width, 640u);
  EXPECT_EQ(back.height, 480u);
  EXPECT_TRUE(back.X_WC.isApprox(a.cloud.X_WC, 1e-6));
}
