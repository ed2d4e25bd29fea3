// Preparing a view: filters, plane removal, clustering, on a synthetic scene
// and on the real captured scan.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../expect_error.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/cloud_filters.h"
#include "core/cloud/cloud_stats.h"
#include "core/cloud/features.h"
#include "core/cloud/plane_fit.h"
#include "core/cloud/spatial_grid.h"
#include "core/cloud/view_prep.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "../common/shared_data.h"

using namespace gengrasp;

namespace {


template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

void add_box(PointCloud& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double step) {
  for (double x = lo.x(); x <= hi.x() + 1e-9; x += step)
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += step)
      for (double z = lo.z(); z <= hi.z() + 1e-9; z += step) {
        const bool surface = x - lo.x() < step / 2 || hi.x() - x < step / 2 || y - lo.y() < step / 2 ||
                             hi.y() - y < step / 2 || hi.z() - z < step / 2;
        if (surface) c.points.emplace_back(x, y, z);
      }
}

// A 1 m table at z = 0 with a large box and a small box on it, a camera above,
// NaNs mixed in, and a far "wall".
PointCloud tabletop(Rng& rng) {
  PointCloud c;
  for (double x = -0.5; x <= 0.5; x += 0.005)
    for (double y = -0.5; y <= 0.5; y += 0.005) c.points.emplace_back(x, y, rng.normal(0, 0.001));
  add_box(c, {-0.2, -0.1, 0.0}, {0.0, 0.1, 0.15}, 0.005);   // big box, top at 15 cm
  add_box(c, {0.2, 0.2, 0.0}, {0.26, 0.26, 0.06}, 0.005);   // small box
  for (double y = -0.5; y <= 0.5; y += 0.01)                // wall 3 m away
    for (double z = 0; z <= 0.5; z += 0.01) c.points.emplace_back(3.0, y, z);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 500; ++i) c.points.emplace_back(nan, nan, nan);
  make_unorganised(c);
  c.X_WC = look_at({0.0, -0.6, 0.8}, {0, 0, 0});
  c.source = "tabletop";
  return c;
}

}  // namespace

TEST(SpatialGrid, MatchesBruteForce) {
  Rng rng(1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.1, 0.1));
  pts.emplace_back(1e9, -1e9, 5e8);  // a far outlier is clamped, not lost
  pts.emplace_back(std::nan(""), 0, 0);  // non-finite points are not indexed
  SpatialGrid grid;
  grid.build(pts, 0.1);
  EXPECT_EQ(grid.order().size(), pts.size() - 1);
  std::vector<int> found;
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-0.2, 0.2));
    const double r = q % 2 ? 0.1 : 0.27;  // radius equal to and larger than the cell
    grid.radius_search(pts, p, r, found);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      if ((pts[i] - p).norm() <= r) expected.push_back(static_cast<int>(i));
    EXPECT_EQ(found, expected);
  }
  grid.radius_search(pts, Eigen::Vector3d(1e9, -1e9, 5e8), 1.0, found);
  EXPECT_EQ(found.size(), 1u);
}

TEST(Filters, VoxelGridCropAndOutliers) {
  PointCloud c;
  for (int i = 0; i < 10; ++i) c.points.emplace_back(0.001f * i, 0, 0);  // one 1 cm voxel
  c.points.emplace_back(0.0155f, 0, 0);                                 // the next voxel
  c.points.emplace_back(std::nanf(""), 0, 0);
  make_unorganised(c);
  const PointCloud v = voxel_downsample(c, 0.01);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v.points[0].x(), 0.0045, 1e-6);
  EXPECT_NEAR(v.points[1].x(), 0.0155, 1e-6);
  const PointCloud cropped = crop_box(c, parse_workspace("0.005,-1,-1,0.1,1,1", "--workspace"));
  EXPECT_EQ(cropped.size(), 6u);
  EXPECT_THROW_MESSAGE(parse_workspace("0,0,0,1,1", "--workspace"), InputError, "expected X0,Y0,Z0,X1,Y1,Z1");
  EXPECT_THROW_MESSAGE(parse_workspace("0,0,0,1,1,x", "--workspace"), InputError, "'x' is not a finite number");
  // A dense blob plus one far point: the far point is the outlier.
  Rng rng(2);
  PointCloud blob;
  for (int i = 0; i < 500; ++i) blob.points.emplace_back(rng.normal(0, 0.01), rng.normal(0, 0.01), rng.normal(0, 0.01));
  blob.points.emplace_back(0.5f, 0.5f, 0.5f);
  make_unorganised(blob);
  const PointCloud kept = remove_statistical_outliers(blob, OutlierParams{});
  EXPECT_LT(kept.size(), blob.size());
  for (const auto& p : kept.points) EXPECT_LT(p.norm(), 0.2f);
}

TEST(PlaneFit, FindsNoisyPlaneAmongClutter) {
  Rng rng(3);
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.2, 1).normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  for (int i = 0; i < 20000; ++i)
    pts.push_back((rng.uniform(-1, 1) * u + rng.uniform(-1, 1) * v + rng.normal(0, 0.002) * n +
                   Eigen::Vector3d(0, 0, 0.3)).cast<float>());
  for (int i = 0; i < 8000; ++i) pts.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
  PlaneFitParams params;
  Rng r(4);
  const PlaneFit fit = fit_plane_ransac(pts, params, r);
  ASSERT_TRUE(fit.found);
  EXPECT_GT(std::abs(fit.coefficients.head<3>().dot(n)), 0.9999);
  EXPECT_GT(fit.inliers.size(), 19500u);
  EXPECT_LT(fit.inliers.size(), 20000u + 8000u / 40);
}

TEST(ViewPrep, TabletopGivesTheLargestObject) {
  Rng rng(5);
  const PointCloud scene = tabletop(rng);
  ViewPrepParams p;
  p.workspace = parse_workspace("-0.6,-0.6,-0.1,0.6,0.6,0.5", "--workspace");
  const PreparedView v = prepare_view(scene, p);
  ASSERT_TRUE(v.plane.has_value());
  const Eigen::Vector3d n = v.plane->coefficients.head<3>();
  EXPECT_GT(n.z(), 0.999);  // the table, oriented towards the camera
  EXPECT_NEAR(v.plane->coefficients[3], 0.0, 0.003);
  ASSERT_EQ(v.clusters.size(), 2u);
  EXPECT_EQ(v.object_cluster, 0);
  const CloudStats s = compute_stats(v.object);
  EXPECT_NEAR(s.centroid.x(), -0.1, 0.02);
  EXPECT_NEAR(s.max.z(), 0.15, 0.005);
  EXPECT_GT(s.min.z(), 0.005);  // nothing of the table is left
  EXPECT_EQ(v.stats.finite_points, scene.size() - 500);
  EXPECT_LT(v.stats.in_workspace, v.stats.finite_points);  // the wall was cropped
  EXPECT_TRUE(v.object.X_WC.isApprox(scene.X_WC));
  // The cluster nearest a point on the small box.
  p.choice = ClusterChoice::kNearest;
  p.near_point = Eigen::Vector3d(0.23, 0.23, 0.07);
  const PreparedView w = prepare_view(scene, p);
  EXPECT_EQ(w.object_cluster, 1);
  EXPECT_NEAR(compute_stats(w.object).centroid.x(), 0.23, 0.01);
  // Same seed, same result.
  EXPECT_EQ(prepare_view(scene, p).object.points, w.object.points);
}

TEST(ViewPrep, BadInputs) {
  PointCloud empty;
  empty.source = "empty.pcd";
  EXPECT_NE(input_error_of([&] { prepare_view(empty); }).find("no points"), std::string::npos);
  PointCloud nan_cloud;
  nan_cloud.source = "nan.pcd";
  nan_cloud.points.assign(50, Eigen::Vector3f::Constant(std::nanf("")));
  EXPECT_NE(input_error_of([&] { prepare_view(nan_cloud); }).find("all 50 points are NaN"), std::string::npos);
  // The tabletop in millimetres: refused with the scale option named; accepted when scaled.
  Rng rng(6);
  PointCloud mm = tabletop(rng);
  for (auto& q : mm.points) q *= 1000.f;
  mm.X_WC.translation() *= 1000.0;
  const std::string msg = input_error_of([&] { prepare_view(mm); });
  EXPECT_NE(msg.find("millimetres"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--scale 0.001"), std::string::npos) << msg;
  ViewPrepParams p;
  p.unit_scale = 0.001;
  p.workspace = parse_workspace("-0.6,-0.6,-0.1,0.6,0.6,0.5", "--workspace");
  EXPECT_EQ(prepare_view(mm, p).clusters.size(), 2u);
  // A workspace box that holds nothing.
  p.workspace = parse_workspace("5,5,5,6,6,6", "--workspace");
  EXPECT_NE(input_error_of([&] { prepare_view(mm, p); }).find("workspace box"), std::string::npos);
  // Too few points for a cluster.
  PointCloud few;
  for (int i = 0; i < 20; ++i) few.points.emplace_back(0.001f * i, 0, 0.5f);
  make_unorganised(few);
  ViewPrepParams q;
  q.remove_plane = false;
  EXPECT_NE(input_error_of([&] { prepare_view(few, q); }).find("no cluster of at least 100"),
            std::string::npos);
}

TEST(ViewPrepScan, RealScanTableRemovedObjectsClustered) {
  GENGRASP_REQUIRE_SHARED(testdata::kMilkScan);
  const PointCloud scan = load_cloud(testdata::shared_path(testdata::kMilkScan));
  ViewPrepParams p;
  // The table lies 0.5-1.2 m in front of the camera; the box drops far walls and floor.
  p.workspace = parse_workspace("-0.6,-0.5,0.4,0.6,0.3,1.2", "--workspace");
  const PreparedView v = prepare_view(scan, p);
  ASSERT_TRUE(v.plane.has_value());
  EXPECT_GT(v.stats.plane_inliers, 100000u);  // the table is most of the box
  // The plane faces the camera (at the origin) and lies in front of it.
  const Eigen::Vector4d& c = v.plane->coefficients;
  EXPECT_GT(c[3], 0.3);
  EXPECT_LT(v.stats.above_plane, v.stats.in_workspace / 3);
  // The three objects on the table are clusters of thousands of points.
  ASSERT_GE(v.clusters.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(v.clusters[k].size(), 5000u) << k;
    const CloudStats s = compute_stats(v.clusters[k]);
    EXPECT_GT(s.extent().maxCoeff(), 0.08) << k;   // objects, not specks
    EXPECT_LT(s.extent().maxCoeff(), 0.35) << k;
    for (const auto& q : v.clusters[k].points)     // above the table
      ASSERT_GT(c.head<3>().cast<float>().dot(q) + c[3], 0.0) << k;
  }
  EXPECT_GT(v.object.size(), 1000u);
  // Finite normals and features on the object, in both descriptor kinds.
  for (DescriptorKind kind : {DescriptorKind::kCurvature, DescriptorKind::kFpfh}) {
    FeatureParams fp;
    fp.descriptor = kind;
    const SurfaceFeatures f = compute_features(v.object, fp);
    EXPECT_GT(f.size(), v.object.size() * 95 / 100);
    std::vector<float> r(f.descriptor_dim());
    for (std::size_t i = 0; i < f.size(); ++i) {
      const SurfaceFeature& s = f.points[i];
      ASSERT_TRUE(s.normal().allFinite());
      ASSERT_NEAR(s.normal().norm(), 1.0, 1e-9);
      ASSERT_GE(s.normal().dot(-s.p), 0.0);  // towards the camera at the origin
      ASSERT_TRUE(std::isfinite(s.k1) && std::isfinite(s.k2));
      f.descriptor_of(i, r.data());
      for (float x : r) ASSERT_TRUE(std::isfinite(x));
    }
  }
}

// A camera pose that puts the points behind the camera is detected (plan and cloud inspect warn).
TEST(CloudStats, FractionInFrontOfTheCamera) {
  PointCloud c;
  c.points = {{0, 0, 1}, {0.1f, 0, 2}, {0, 0, -1}, {std::nanf(""), 0, 0}};
  make_unorganised(c);
  EXPECT_DOUBLE_EQ(fraction_in_front_of_camera(c), 2.0 / 3.0);  // NaN left out
  c.X_WC.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // looking along -z
  EXPECT_DOUBLE_EQ(fraction_in_front_of_camera(c), 1.0 / 3.0);
  c.X_WC.translation() = Eigen::Vector3d(0, 0, -5);  // behind every point, looking away from them
  EXPECT_DOUBLE_EQ(fraction_in_front_of_camera(c), 0.0);
  EXPECT_DOUBLE_EQ(fraction_in_front_of_camera(PointCloud{}), 0.0);
}

// The table given by the user replaces the fit; a known up orients it and rejects a tilted plane.
TEST(ViewPrep, GivenTableAndUp) {
  Rng rng(5);
  const PointCloud scene = tabletop(rng);
  ViewPrepParams p;
  p.workspace = parse_workspace("-0.6,-0.6,-0.1,0.6,0.6,0.5", "--workspace");
  // Given upside down (normal -z) but with up +z: the normal is turned up, the object kept.
  p.table = Eigen::Vector4d(0, 0, -2, 0);
  p.up = Eigen::Vector3d(0, 0, 1);
  const PreparedView v = prepare_view(scene, p);
  ASSERT_TRUE(v.plane.has_value());
  EXPECT_TRUE(v.plane->coefficients.isApprox(Eigen::Vector4d(0, 0, 1, 0)));
  EXPECT_NEAR(compute_stats(v.object).max.z(), 0.15, 0.005);
  EXPECT_GT(v.stats.plane_inliers, 30000u);
  // Fitted, with up along x: the table is tilted 90 degrees from it, so it is not taken.
  p.table.reset();
  p.up = Eigen::Vector3d(1, 0, 0);
  const PreparedView w = prepare_view(scene, p);
  EXPECT_FALSE(w.plane.has_value());
  ASSERT_FALSE(w.stats.warnings.empty());
  EXPECT_NE(w.stats.warnings.back().find("not the table"), std::string::npos) << w.stats.warnings.back();
  // A table without a normal is refused.
  p.table = Eigen::Vector4d(0, 0, 0, 1);
  EXPECT_THROW_MESSAGE(prepare_view(scene, p), std::invalid_argument, "the given table has no normal");
}
