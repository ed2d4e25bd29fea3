// Link surfaces: unions of shapes, receptive-field closest points, surface samples.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/hand/link_surface.h"
#include "core/hand/primitive_distance.h"
#include "hand_test_util.h"
#include "../common/shared_data.h"

using namespace gengrasp;

namespace {

Shape box_shape(const Eigen::Vector3d& size, const Pose& X_LS) {
  Shape s;
  s.type = ShapeType::kBox;
  s.box_size = size;
  s.X_LS = X_LS;
  return s;
}

Shape sphere_shape(double r, const Eigen::Vector3d& c) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius = r;
  s.X_LS = make_pose(c, Eigen::Quaterniond::Identity());
  return s;
}

}  // namespace

TEST(LinkSurface, UnionOfShapesAgainstEachShape) {
  const Pose X_LB = make_pose(Eigen::Vector3d(0.01, 0, 0), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())));
  const Shape box = box_shape(Eigen::Vector3d(0.04, 0.02, 0.03), X_LB);
  const Shape ball = sphere_shape(0.015, Eigen::Vector3d(0.03, 0.0, 0.01));
  const LinkSurface surface({box, ball});
  Rng rng(31);
  for (int n = 0; n < 3000; ++n) {
    const Eigen::Vector3d p(rng.uniform(-0.06, 0.08), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
    const double d_box = closest_on_box(0.5 * box.box_size, X_LB.inverse() * p).signed_distance;
    const double d_ball = (p - ball.X_LS.translation()).norm() - ball.radius;
    const SurfacePoint sp = surface.closest(p);
    ASSERT_NEAR(sp.signed_distance, std::min(d_box, d_ball), 1e-12);
    ASSERT_NEAR(surface.signed_distance(p), std::min(d_box, d_ball), 1e-12);
    ASSERT_NEAR(surface.penetration_depth(p), std::max(0.0, -std::min(d_box, d_ball)), 1e-12);
    // The closest point lies on the surface of one shape, at the reported distance.
    ASSERT_NEAR((sp.p - p).norm(), std::abs(sp.signed_distance), 1e-12);
    ASSERT_NEAR(std::min(std::abs(closest_on_box(0.5 * box.box_size, X_LB.inverse() * sp.p).signed_distance),
                         std::abs((sp.p - ball.X_LS.translation()).norm() - ball.radius)),
                0.0, 1e-12);
    ASSERT_TRUE(surface.bounds().contains(sp.p) || surface.bounds().exteriorDistance(sp.p) < 1e-12);
  }
  // Every point of the shapes is inside the bounding sphere.
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d p(rng.uniform(-0.06, 0.08), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
    if (surface.signed_distance(p) <= 0) {
      ASSERT_LE((p - surface.sphere_center()).norm(), surface.sphere_radius() + 1e-12);
    }
  }
}

TEST(LinkSurface, ReceptiveFieldPointOfEq10) {
  // reference: method.md, Eq. 10 — a is the closest point of the link surface to p.
  const LinkSurface surface({sphere_shape(0.01, Eigen::Vector3d(0.1, 0, 0))});
  const SurfacePoint a = surface.closest(Eigen::Vector3d(0.1, 0, 0.015));
  EXPECT_NEAR((a.p - Eigen::Vector3d(0.1, 0, 0.01)).norm(), 0, 1e-15);
  EXPECT_NEAR(a.signed_distance, 0.005, 1e-15);
  EXPECT_NEAR((a.n - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);
  // A point inside the link: distance negative, the normal still points outwards.
  const SurfacePoint in = surface.closest(Eigen::Vector3d(0.1, 0, 0.004));
  EXPECT_NEAR(in.signed_distance, -0.006, 1e-15);
  EXPECT_NEAR((in.n - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);
  EXPECT_TRUE(LinkSurface().empty());
  EXPECT_TRUE(std::isinf(LinkSurface().closest(Eigen::Vector3d::Zero()).signed_distance));
}

TEST(SurfaceSamples, OnTheSurfaceWithOutwardNormals) {
  const HandModel m = load_hand(test::bundled_hand_path());
  for (int link : m.contact_links()) {
    const LinkSurface& s = m.surface(link);
    Rng rng(40 + link);
    const auto samples = sample_surface(s, {}, rng);
    ASSERT_EQ(samples.size(), 500u) << m.link(link).name;
    for (const SurfaceSample& x : samples) {
      ASSERT_NEAR(s.signed_distance(x.p), 0.0, 1e-9) << m.link(link).name;
      ASSERT_NEAR(x.n.norm(), 1.0, 1e-12);
      ASSERT_GT(s.signed_distance(x.p + 1e-4 * x.n), 0.0);
      ASSERT_LT(s.signed_distance(x.p - 1e-4 * x.n), 0.0);
    }
    // Deterministic for a seed.
    Rng again(40 + link);
    EXPECT_EQ(sample_surface(s, {}, again).front().p, samples.front().p);
  }
}

TEST(SurfaceSamples, AreaUniformOnABox) {
  const Shape box = box_shape(Eigen::Vector3d(0.01, 0.02, 0.04), Pose::Identity());
  const LinkSurface s({box});
  Rng rng(41);
  SurfaceSamplingParams params;
  params.count = 70000;
  const auto samples = sample_surface(s, params, rng);
  ASSERT_EQ(samples.size(), 70000u);
  // Share of samples on the faces normal to x, y, z: areas 8, 4, 2 (x1e-4 m^2), i.e. 4/7, 2/7, 1/7.
  int count[3] = {0, 0, 0};
  for (const SurfaceSample& x : samples) {
    int k = 0;
    x.n.cwiseAbs().maxCoeff(&k);
    ++count[k];
  }
  EXPECT_NEAR(count[0] / 70000.0, 4.0 / 7, 0.01);
  EXPECT_NEAR(count[1] / 70000.0, 2.0 / 7, 0.01);
  EXPECT_NEAR(count[2] / 70000.0, 1.0 / 7, 0.01);
}

TEST(SurfaceSamples, MeshLinkOfTheAllegroHand) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  const int tip = m.link_index("link_7.0_tip");
  const LinkSurface& s = m.surface(tip);
  Rng rng(42);
  const auto samples = sample_surface(s, {}, rng);
  ASSERT_EQ(samples.size(), 500u);
  for (const SurfaceSample& x : samples) ASSERT_NEAR(s.signed_distance(x.p), 0.0, 1e-9);
  EXPECT_GT(s.area(), 1e-4);
}
