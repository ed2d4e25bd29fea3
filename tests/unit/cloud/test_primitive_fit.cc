// Spheres, cylinders and boxes fitted to the part of an object one view shows
// (core/cloud/primitive_fit.h): the physics check's stand-in uses them.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/cloud/primitive_fit.h"
#include "core/common/random.h"

using namespace gengrasp;

namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kCamera(0.6, -0.2, 0.5);

// Points of a surface given by `at(a, b)` for a, b in [0, 1), those facing the
// camera (outward normal `normal(a, b)` towards it), with 1 mm of noise.
template <class At, class Normal>
std::vector<Eigen::Vector3d> seen(At at, Normal normal, Rng& rng, int n = 60) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = (i + 0.5) / n, b = (j + 0.5) / n;
      const Eigen::Vector3d x = at(a, b);
      if (normal(a, b).dot(kCamera - x) <= 0 || x.z() < 0.01) continue;  // hidden, or lost with the table
      p.push_back(x + 0.001 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()));
    }
  return p;
}

Eigen::Vector3d on_sphere(double a, double b) {
  const double th = kPi * a, ph = 2 * kPi * b;
  return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
}

// A lying cylinder of radius r and length l, its axis horizontal at `yaw`, resting on z = 0.
struct Lying {
  double r, l, yaw;
  Eigen::Vector3d u() const { return {std::cos(yaw), std::sin(yaw), 0}; }
  Eigen::Vector3d e1() const { return {-std::sin(yaw), std::cos(yaw), 0}; }
  Eigen::Vector3d radial(double b) const {
    return std::cos(2 * kPi * b) * e1() + std::sin(2 * kPi * b) * Eigen::Vector3d::UnitZ();
  }
  Eigen::Vector3d at(double a, double b) const { return Eigen::Vector3d(0.02, 0.01, r) + (a - 0.5) * l * u() + r * radial(b); }
};

}  // namespace

TEST(PrimitiveFit, TheSeenHalfOfABallIsItsSphere) {
  Rng rng(1);
  const double r = 0.045;
  const Eigen::Vector3d c(0.01, -0.02, r);
  const auto p = seen([&](double a, double b) -> Eigen::Vector3d { return c + r * on_sphere(a, b); }, on_sphere, rng);
  ASSERT_GT(p.size(), 500u);
  const PrimitiveFit f = fit_resting_primitive(p, kCamera);
  ASSERT_EQ(f.kind, PrimitiveFit::Kind::kSphere);
  EXPECT_NEAR(f.radius, r, 0.002);
  EXPECT_NEAR((f.centre - c).norm(), 0.0, 0.003);
  EXPECT_GT(f.inliers, 0.9);
  EXPECT_GT(f.facing, 0.99);
  EXPECT_LT(f.rms, 0.0015);
}

TEST(PrimitiveFit, TheSeenHalfOfALyingTubeIsItsCylinder) {
  Rng rng(2);
  for (double yaw : {0.3, 1.2, 2.6}) {
    const Lying t{0.03, 0.25, yaw};
    const auto p = seen([&](double a, double b) -> Eigen::Vector3d { return t.at(a, b); }, [&](double, double b) -> Eigen::Vector3d { return t.radial(b); }, rng);
    const PrimitiveFit f = fit_resting_primitive(p, kCamera);
    SCOPED_TRACE("yaw " + std::to_string(yaw));
    ASSERT_EQ(f.kind, PrimitiveFit::Kind::kCylinder);
    EXPECT_NEAR(f.radius, t.r, 0.002);
    EXPECT_NEAR(f.length, t.l, 0.01);
    EXPECT_GT(std::abs(f.axis.dot(t.u())), std::cos(0.1));  // within the 5 deg axis grid
    EXPECT_NEAR(f.centre.z(), t.r, 0.003);                   // resting on the table
  }
}

// What no primitive explains keeps its patches: the inside of a trough (it fits a circle but
// faces away from the camera), a ball held in the air; a box's faces are no sphere or tube.
TEST(PrimitiveFit, TroughsAndFloatingBallsAreNotPrimitivesNorIsABoxRound) {
  Rng rng(3);
  std::vector<Eigen::Vector3d> box;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double a = i / 40.0, b = j / 40.0;
      box.push_back({0.04, -0.06 + 0.12 * a, 0.01 + 0.1 * b});   // the face towards +x
      box.push_back({-0.04 + 0.08 * a, -0.06, 0.01 + 0.1 * b});  // the face towards -y
      box.push_back({-0.04 + 0.08 * a, -0.06 + 0.12 * b, 0.11}); // the top
    }
  PrimitiveFitParams round_only;  // a box is a box when boxes are asked for (below), not a sphere or a tube
  round_only.boxes = false;
  round_only.standing_cylinders = false;
  EXPECT_EQ(fit_resting_primitive(box, kCamera, round_only).kind, PrimitiveFit::Kind::kNone);
  EXPECT_EQ(fit_resting_primitive(box, kCamera).kind, PrimitiveFit::Kind::kBox);

  const Lying inside{0.05, 0.25, 0.4};
  std::vector<Eigen::Vector3d> trough;  // the lower half's inner surface, seen from above
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 25; ++j) trough.push_back(inside.at((i + 0.5) / 50, 0.5 + 0.5 * (j + 0.5) / 25));
  PrimitiveFit cylinder;
  EXPECT_EQ(fit_resting_primitive(trough, kCamera, {}, nullptr, &cylinder).kind, PrimitiveFit::Kind::kNone);
  EXPECT_EQ(cylinder.kind, PrimitiveFit::Kind::kCylinder);  // it fits ...
  EXPECT_LT(cylinder.facing, 0.5);                          // ... from inside

  const Eigen::Vector3d high(0, 0, 0.2);
  const auto floating = seen([&](double a, double b) -> Eigen::Vector3d { return high + 0.04 * on_sphere(a, b); }, on_sphere, rng);
  PrimitiveFit sphere;
  EXPECT_EQ(fit_resting_primitive(floating, kCamera, {}, &sphere).kind, PrimitiveFit::Kind::kNone);
  EXPECT_NEAR(sphere.radius, 0.04, 0.002);  // a sphere, but not resting on the table

  EXPECT_EQ(fit_resting_primitive({}, kCamera).kind, PrimitiveFit::Kind::kNone);
}

// Standing cans and cartons (on by default): the wall and top one view shows of a can is its
// cylinder (bottom on the table, top where the points end), the faces of a carton its box.
TEST(PrimitiveFit, StandingCansAndBoxesWhenAskedFor) {
  Rng rng(4);
  PrimitiveFitParams params;
  params.standing_cylinders = true;
  params.boxes = true;
  const double r = 0.035, h = 0.12;
  const Eigen::Vector3d axis_at(0.01, 0.02, 0.0);
  std::vector<Eigen::Vector3d> can = seen(
      [&](double a, double b) -> Eigen::Vector3d {
        return axis_at + Eigen::Vector3d(r * std::cos(2 * kPi * a), r * std::sin(2 * kPi * a), h * b);
      },
      [&](double a, double) -> Eigen::Vector3d { return {std::cos(2 * kPi * a), std::sin(2 * kPi * a), 0.0}; }, rng);
  for (int i = 0; i < 20; ++i)  // the top face, seen from above
    for (int j = 0; j < 20; ++j) {
      const Eigen::Vector3d x = axis_at + Eigen::Vector3d(-r + 2 * r * (i + 0.5) / 20, -r + 2 * r * (j + 0.5) / 20, h);
      if ((x - axis_at).head<2>().norm() < r - 0.002) can.push_back(x);
    }
  PrimitiveFit standing, box;
  const PrimitiveFit f = fit_resting_primitive(can, kCamera, params, nullptr, nullptr, &standing, &box);
  ASSERT_EQ(f.kind, PrimitiveFit::Kind::kCylinder);
  EXPECT_GT(std::abs(f.axis.z()), 0.99);
  EXPECT_NEAR(f.radius, r, 0.002);
  EXPECT_NEAR(f.length, h, 0.004);
  EXPECT_NEAR((f.centre.head<2>() - axis_at.head<2>()).norm(), 0.0, 0.002);
  EXPECT_EQ(box.kind, PrimitiveFit::Kind::kBox);  // tried, but a can's wall is not flat
  EXPECT_LT(box.inliers, params.min_inliers);
  // Not asked for: patches.
  PrimitiveFitParams round_only;
  round_only.boxes = false;
  round_only.standing_cylinders = false;
  EXPECT_EQ(fit_resting_primitive(can, kCamera, round_only).kind, PrimitiveFit::Kind::kNone);

  // A carton turned 0.5 rad: its two faces towards the camera and its top.
  const double yaw = 0.5, sx = 0.09, sy = 0.06, sz = 0.2;
  const Eigen::Vector3d u(std::cos(yaw), std::sin(yaw), 0), v(-std::sin(yaw), std::cos(yaw), 0);
  std::vector<Eigen::Vector3d> carton;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      const double a = (i + 0.5) / 40 - 0.5, b = (j + 0.5) / 40;
      const Eigen::Vector3d faces[3] = {0.5 * sx * u + a * sy * v + Eigen::Vector3d(0, 0, 0.01 + b * (sz - 0.01)),
                                        -0.5 * sy * v + a * sx * u + Eigen::Vector3d(0, 0, 0.01 + b * (sz - 0.01)),
                                        a * sx * u + (b - 0.5) * sy * v + Eigen::Vector3d(0, 0, sz)};
      const Eigen::Vector3d normals[3] = {u, -v, Eigen::Vector3d::UnitZ()};
      for (int k = 0; k < 3; ++k)
        if (normals[k].dot(kCamera - faces[k]) > 0)
          carton.push_back(faces[k] + 0.0005 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()));
    }
  const PrimitiveFit c = fit_resting_primitive(carton, kCamera, params);
  ASSERT_EQ(c.kind, PrimitiveFit::Kind::kBox);
  const bool along_u = std::abs(c.axis.dot(u)) > std::cos(0.05);
  EXPECT_TRUE(along_u || std::abs(c.axis.dot(v)) > std::cos(0.05));  // within the 2 deg yaw grid
  EXPECT_NEAR(along_u ? c.size.x() : c.size.y(), sx, 0.006);
  EXPECT_NEAR(along_u ? c.size.y() : c.size.x(), sy, 0.006);
  EXPECT_NEAR(c.size.z(), sz, 0.003);
  EXPECT_GT(c.inliers, 0.9);

  // The inside of an upright bowl or cup faces away from the camera: no standing cylinder.
  std::vector<Eigen::Vector3d> inside;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 30; ++j) {
      const double th = 2 * kPi * (i + 0.5) / 60;
      const Eigen::Vector3d x(r * std::cos(th), r * std::sin(th), 0.02 + 0.08 * (j + 0.5) / 30);
      if (Eigen::Vector3d(-std::cos(th), -std::sin(th), 0).dot(kCamera - x) > 0) inside.push_back(x);
    }
  EXPECT_EQ(fit_resting_primitive(inside, kCamera, params).kind, PrimitiveFit::Kind::kNone);
}
