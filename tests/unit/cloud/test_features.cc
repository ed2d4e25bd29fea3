// Surface features: normals, principal curvatures and frames on shapes of
// known curvature, FPFH, and the bad inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cloud/features.h"
#include "core/common/error.h"
#include "core/common/random.h"

using namespace gengrasp;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Points on a sphere of radius R around c (Fibonacci lattice, ~`spacing` apart)
// with a little noise.
PointCloud sphere(double R, const Eigen::Vector3d& c, double spacing, double noise, Rng& rng) {
  PointCloud cloud;
  const int n = static_cast<int>(4 * kPi * R * R / (spacing * spacing));
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z), th = golden * i;
    const Eigen::Vector3d u(r * std::cos(th), r * std::sin(th), z);
    cloud.points.push_back((c + (R + rng.normal(0, noise)) * u).cast<float>());
  }
  make_unorganised(cloud);
  return cloud;
}

// A cylinder of radius R along the axis `axis` through the origin, length L.
PointCloud cylinder(double R, double L, const Eigen::Vector3d& axis, double spacing, Rng& rng) {
  PointCloud cloud;
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d u = a.unitOrthogonal(), v = a.cross(u);
  const int na = static_cast<int>(2 * kPi * R / spacing), nl = static_cast<int>(L / spacing);
  for (int i = 0; i < nl; ++i)
    for (int j = 0; j < na; ++j) {
      const double th = 2 * kPi * (j + 0.5 * (i % 2)) / na, s = -L / 2 + i * spacing;
      const Eigen::Vector3d p = s * a + R * (std::cos(th) * u + std::sin(th) * v);
      cloud.points.push_back((p + Eigen::Vector3d(rng.normal(0, 1e-5), 0, 0)).cast<float>());
    }
  make_unorganised(cloud);
  return cloud;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

void expect_valid_frame(const SurfaceFeature& f) {
  EXPECT_NEAR((f.R.transpose() * f.R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-9);
  EXPECT_NEAR(f.R.determinant(), 1, 1e-9);
  EXPECT_GE(f.q.w(), 0);
  EXPECT_NEAR((f.q.toRotationMatrix() - f.R).norm(), 0, 1e-9);
  EXPECT_GE(f.k1, f.k2);
}

}  // namespace

TEST(Features, SphereCurvaturesAreOneOverR) {
  Rng rng(1);
  const double R = 0.05;
  const Eigen::Vector3d c(0.1, -0.2, 0.8), viewpoint(0, 0, 0);
  const PointCloud cloud = sphere(R, c, 0.003, 2e-5, rng);
  const SurfaceFeatures f = compute_features(cloud, viewpoint);
  ASSERT_GT(f.size(), cloud.size() * 9 / 10);
  std::vector<double> k1, k2;
  for (const SurfaceFeature& s : f.points) {
    expect_valid_frame(s);
    const Eigen::Vector3d outward = (s.p - c).normalized();
    // Normals face the viewpoint: outward on the visible half, inward on the back.
    EXPECT_GE(s.normal().dot(viewpoint - s.p), 0);
    EXPECT_GT(std::abs(s.normal().dot(outward)), 0.99);
    if (outward.dot(viewpoint - s.p) > 0.3 * (viewpoint - s.p).norm()) {  // seen from outside
      k1.push_back(s.k1);
      k2.push_back(s.k2);
    }
  }
  ASSERT_GT(k1.size(), 200u);
  EXPECT_NEAR(median(k1), 1 / R, 0.08 / R);
  EXPECT_NEAR(median(k2), 1 / R, 0.08 / R);
}

TEST(Features, SphereSeenFromInsideIsConcave) {
  Rng rng(2);
  const double R = 0.08;
  const PointCloud cloud = sphere(R, Eigen::Vector3d::Zero(), 0.004, 0.0, rng);
  const SurfaceFeatures f = compute_features(cloud, Eigen::Vector3d::Zero());  // viewpoint inside
  std::vector<double> k1;
  for (const auto& s : f.points) k1.push_back(s.k1);
  EXPECT_NEAR(median(k1), -1 / R, 0.08 / R);
}

TEST(Features, CylinderCurvaturesAreOneOverRAndZero) {
  Rng rng(3);
  const double R = 0.03;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 0.3, 0.2).normalized();
  const PointCloud cloud = cylinder(R, 0.2, axis, 0.0025, rng);
  const Eigen::Vector3d viewpoint(0, 0, 1);
  const SurfaceFeatures f = compute_features(cloud, viewpoint);
  std::vector<double> k1, k2, along;
  for (const SurfaceFeature& s : f.points) {
    expect_valid_frame(s);
    const Eigen::Vector3d radial = (s.p - s.p.dot(axis) * axis).normalized();
    if (std::abs(s.p.dot(axis)) > 0.08) continue;  // away from the open ends
    if (radial.dot(viewpoint - s.p) < 0.3 * (viewpoint - s.p).norm()) continue;  // visible side
    k1.push_back(s.k1);
    k2.push_back(s.k2);
    along.push_back(std::abs(s.R.col(0).dot(axis)));  // x = direction of k1: around, not along
  }
  ASSERT_GT(k1.size(), 200u);
  EXPECT_NEAR(median(k1), 1 / R, 0.08 / R);
  EXPECT_NEAR(median(k2), 0.0, 0.05 / R);
  EXPECT_LT(median(along), 0.1);
}

TEST(Features, PlaneIsFlatWithNormalTowardsViewpoint) {
  PointCloud cloud;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) cloud.points.emplace_back(0.004f * i, 0.004f * j, 0.5f);
  make_unorganised(cloud);
  cloud.X_WC.translation() = Eigen::Vector3d(0.1, 0.1, 1.5);  // above: normals +z
  const SurfaceFeatures f = compute_features(cloud);
  ASSERT_EQ(f.size(), cloud.size());
  for (const auto& s : f.points) {
    EXPECT_NEAR(s.normal().z(), 1.0, 1e-6);
    EXPECT_NEAR(s.k1, 0, 1e-3);
    EXPECT_NEAR(s.k2, 0, 1e-3);
  }
  EXPECT_EQ(f.points[7].index, 7);  // features follow the input order
  cloud.X_WC.translation() = Eigen::Vector3d(0.1, 0.1, -1.5);  // below: normals -z
  EXPECT_NEAR(compute_features(cloud).points[0].normal().z(), -1.0, 1e-6);
}

TEST(Features, RotatingTheCloudRotatesFramesAndKeepsCurvatures) {
  Rng rng(4);
  const PointCloud cloud = cylinder(0.04, 0.1, Eigen::Vector3d::UnitZ(), 0.003, rng);
  const Eigen::Vector3d viewpoint(0.5, 0.2, 0.1);
  const Pose X = make_pose(0.3, -0.1, 0.2, 0.8, 0.2, -0.3, 0.4);
  PointCloud moved = transformed(cloud, X);
  const SurfaceFeatures a = compute_features(cloud, viewpoint);
  const SurfaceFeatures b = compute_features(moved, X * viewpoint);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); i += 17) {
    EXPECT_NEAR(a.points[i].k1, b.points[i].k1, 0.05);
    EXPECT_NEAR(a.points[i].k2, b.points[i].k2, 0.05);
    const Eigen::Vector3d na = X.linear() * a.points[i].normal();
    EXPECT_GT(na.dot(b.points[i].normal()), 0.999);
  }
}

TEST(Features, ThreadCountDoesNotChangeResults) {
  Rng rng(5);
  const PointCloud cloud = sphere(0.06, Eigen::Vector3d(0, 0, 0.7), 0.002, 1e-4, rng);
  FeatureParams one, two;
  one.threads = 1;
  two.threads = 2;
  const SurfaceFeatures a = compute_features(cloud, Eigen::Vector3d::Zero(), one);
  const SurfaceFeatures b = compute_features(cloud, Eigen::Vector3d::Zero(), two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.points[i].index, b.points[i].index);
    EXPECT_EQ(a.points[i].k1, b.points[i].k1);
    EXPECT_EQ(a.points[i].q.coeffs(), b.points[i].q.coeffs());
  }
}

TEST(Features, FpfhHas33FiniteValuesPerPoint) {
  Rng rng(6);
  const PointCloud cloud = sphere(0.05, Eigen::Vector3d(0, 0, 0.6), 0.004, 1e-4, rng);
  FeatureParams p;
  p.descriptor = DescriptorKind::kFpfh;
  const SurfaceFeatures f = compute_features(cloud, Eigen::Vector3d::Zero(), p);
  ASSERT_EQ(f.fpfh.size(), f.size());
  EXPECT_EQ(f.descriptor_dim(), 33);
  float r[33];
  for (std::size_t i = 0; i < f.size(); i += 11) {
    f.descriptor_of(i, r);
    for (int g = 0; g < 3; ++g) {  // three sub-histograms of 11 bins, each summing to 100
      double sum = 0;
      for (int k = 0; k < 11; ++k) {
        EXPECT_TRUE(std::isfinite(r[g * 11 + k]));
        EXPECT_GE(r[g * 11 + k], 0);
        sum += r[g * 11 + k];
      }
      EXPECT_NEAR(sum, 100, 0.5);
    }
  }
  // Independent of the thread count; different on a plane than on a sphere.
  p.threads = 1;
  const SurfaceFeatures one = compute_features(cloud, Eigen::Vector3d::Zero(), p);
  p.threads = 2;
  EXPECT_EQ(one.fpfh, compute_features(cloud, Eigen::Vector3d::Zero(), p).fpfh);
  PointCloud plane;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) plane.points.emplace_back(0.004f * i, 0.004f * j, 0.6f);
  make_unorganised(plane);
  const SurfaceFeatures flat = compute_features(plane, Eigen::Vector3d::Zero(), p);
  const FpfhHistogram& a = flat.fpfh[20 * 40 + 20];
  const FpfhHistogram& b = f.fpfh[f.size() / 2];
  double l1 = 0;
  for (int k = 0; k < 33; ++k) l1 += std::abs(a[k] - b[k]);
  EXPECT_GT(l1, 30.0);
  // Curvature descriptors are (k1, k2).
  const SurfaceFeatures c = compute_features(cloud, Eigen::Vector3d::Zero());
  c.descriptor_of(3, r);
  EXPECT_FLOAT_EQ(r[0], static_cast<float>(c.points[3].k1));
  EXPECT_EQ(c.descriptor_dim(), 2);
  EXPECT_TRUE(c.fpfh.empty());
}

TEST(Features, BadInputs) {
  PointCloud tiny;
  tiny.source = "tiny.pcd";
  for (int i = 0; i < 5; ++i) tiny.points.emplace_back(0.001f * i, 0, 0);
  make_unorganised(tiny);
  std::string msg = input_error_of([&] { compute_features(tiny); });
  EXPECT_NE(msg.find("tiny.pcd"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at least"), std::string::npos) << msg;
  // A sphere in millimetres: no point has neighbours within 1.5 cm... of "metres".
  Rng rng(7);
  PointCloud mm = sphere(50, Eigen::Vector3d(0, 0, 600), 3, 0.0, rng);
  mm.source = "mm.pcd";
  msg = input_error_of([&] { compute_features(mm); });
  EXPECT_NE(msg.find("--scale"), std::string::npos) << msg;
  PointCloud nan_cloud;
  nan_cloud.points.assign(100, Eigen::Vector3f::Constant(std::nanf("")));
  EXPECT_NE(input_error_of([&] { compute_features(nan_cloud); }).find("0 finite"), std::string::npos);
}
