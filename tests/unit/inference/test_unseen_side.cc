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
