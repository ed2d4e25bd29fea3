#include <gtest/gtest.h>

#include <cmath>

#include "core/inference/unseen_side.h"

using namespace gengrasp;

// The visible half of a standing cylinder (radius 3 cm, axis at x = 0.5, y = 0),
// seen from -y: mirrored, its points land on the hidden half of the same surface.
TEST(UnseenSide, MirrorsAVisibleCylinderHalfOntoItsBack) {
  const double R = 0.03;
  std::vector<Eigen::Vector3d> front;
  for (int i = 0; i <= 40; ++i)
    for (int k = 0; k < 10; ++k) {
      const double a = M_PI + M_PI * i / 40.0;  // y <= 0: the side facing the camera
      front.emplace_back(0.5 + R * std::cos(a), R * std::sin(a), 0.01 * k);
    }
  const Eigen::Vector3d camera(0.5, -0.6, 0.3), up(0, 0, 1);
  const auto back = mirror_unseen_side(front, camera, up);
  ASSERT_EQ(back.size(), front.size());
  double worst = 0.0;
  for (size_t i = 0; i < back.size(); ++i) {
    const Eigen::Vector2d h(back[i].x() - 0.5, back[i].y());
    worst = std::max(worst, std::abs(h.norm() - R));  // on the cylinder
    EXPECT_GE(back[i].y(), -1e-3);                      // behind the axis
    EXPECT_DOUBLE_EQ(back[i].z(), front[i].z());        // heights kept
  }
  EXPECT_LT(worst, 0.003);  // the axis estimate (2R / pi behind the centroid) is close
  // Too few points, or a camera straight above: nothing is guessed.
  EXPECT_TRUE(mirror_unseen_side({front.begin(), front.begin() + 5}, camera, up).empty());
}

TEST(UnseenSide, TheAxisOfABoxWhoseTopIsSeenIsItsCentre) {
  // A 2.5 cm deep, 5 cm wide, 14 cm tall box at the origin, seen from +x and above: its front
  // face (x = +1.25 cm) and its top. The cylinder rule (R behind the front) would put the axis
  // 1.25 cm too far back; the top face gives the depth.
  std::vector<Eigen::Vector3d> seen;
  for (int i = 0; i <= 10; ++i)
    for (int k = 0; k <= 28; ++k) seen.emplace_back(0.0125, -0.025 + 0.005 * i, 0.005 * k);
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 5; ++j) seen.emplace_back(0.0125 - 0.005 * j, -0.025 + 0.005 * i, 0.14);
  const Eigen::Vector3d camera(0.6, 0.0, 0.45), up(0, 0, 1);
  const auto a = unseen_axis(seen, camera, up);
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(a->x(), 0.0, 1e-9);
  EXPECT_NEAR(a->y(), 0.0, 1e-9);
  const auto back = turned_about_axis(seen, *a, up);
  EXPECT_NEAR(back[0].x(), -0.0125, 1e-9);  // the front face turned onto the back face
  EXPECT_DOUBLE_EQ(back[0].z(), seen[0].z());
  // Without the top (seen from the side only): a cylinder's rule, R = 2.5 cm behind the front.
  const std::vector<Eigen::Vector3d> side(seen.begin(), seen.begin() + 11 * 29);
  const auto b = unseen_axis(side, camera, up);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->x(), 0.0125 - 0.025, 1e-9);
  EXPECT_FALSE(unseen_axis({seen.begin(), seen.begin() + 5}, camera, up).has_value());
}
