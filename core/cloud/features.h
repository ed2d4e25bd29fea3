// Surface features of a view's points (paper Sec. 4.2): a frame and a
// descriptor per point, x = (v, r) with pose v = (p, q).
//
// Per point p with neighbours N(p) = points within normal_radius:
//  - normal n: PCA over N(p), the direction of least variance, oriented
//    towards the viewpoint (n . (viewpoint - p) >= 0);
//  - principal curvatures and directions: least-squares fit of the height
//    field h(x, y) = a x^2 + b x y + c y^2 + d x + e y + f over N(p) in the
//    tangent frame at p, and the eigen-decomposition of its shape operator
//    (second fundamental form relative to the first). Sign convention:
//    curvature is positive where the surface bends away from the normal,
//    i.e. convex as seen from the sensor: a sphere of radius R seen from
//    outside gives (1/R, 1/R), a cylinder (1/R, 0), a bowl seen from inside
//    negative values. k1 >= k2 (signed), in 1/m;
//  - frame R = [x y z]: z = n, x = direction of k1 projected on the tangent
//    plane, y = z x x; q is R as a unit quaternion with w >= 0;
//  - descriptor r: (k1, k2) (Nr = 2), or FPFH (Rusu 2009, 33 values, PCL)
//    over fpfh_radius.
// Points with fewer than min_neighbours neighbours (or a degenerate
// neighbourhood) get no feature; SurfaceFeatures::skipped counts them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <vector>

#include "core/cloud/point_cloud.h"

namespace gengrasp {

enum class DescriptorKind { kCurvature, kFpfh };

// "curvature" or "fpfh".
const char* descriptor_name(DescriptorKind kind);

struct FeatureParams {
  double normal_radius = 0.015;  // m: PCA normals and curvature fit (Golem's 1.5 cm)
  double fpfh_radius = 0.02;     // m: FPFH neighbourhood (Golem's 2 cm)
  DescriptorKind descriptor = DescriptorKind::kCurvature;
  int min_neighbours = 10;       // points within normal_radius (the point included) needed
  int threads = 0;               // worker threads; 0: all hardware threads
};

struct SurfaceFeature {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();       // position in the cloud's frame
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   // frame: columns x, y, z = normal
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // R as a quaternion, w >= 0
  double k1 = 0, k2 = 0;                             // principal curvatures, 1/m, k1 >= k2
  int index = -1;                                    // the point's index in the input cloud
  Eigen::Vector3d normal() const { return R.col(2); }
};

using FpfhHistogram = std::array<float, 33>;

struct SurfaceFeatures {
  std::vector<SurfaceFeature> points;
  std::vector<FpfhHistogram> fpfh;     // one per point when descriptor == kFpfh, else empty
  DescriptorKind descriptor = DescriptorKind::kCurvature;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  std::size_t skipped = 0;             // input points without a feature

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  // Nr: 2 for curvature, 33 for FPFH.
  int descriptor_dim() const { return descriptor == DescriptorKind::kFpfh ? 33 : 2; }
  // Writes point i's descriptor r (descriptor_dim() floats) to `out`.
  void descriptor_of(std::size_t i, float* out) const;
};

// Features of the finite points of `cloud`, normals facing `viewpoint` (in
// the cloud's frame). Throws InputError naming the cloud when it has fewer
// finite points than min_neighbours, or when no point has min_neighbours
// neighbours within normal_radius (the message suggests checking the units).
SurfaceFeatures compute_features(const PointCloud& cloud, const Eigen::Vector3d& viewpoint,
                                 const FeatureParams& params = {});

// As above, facing the cloud's own camera position X_WC.translation().
SurfaceFeatures compute_features(const PointCloud& cloud, const FeatureParams& params = {});

// The feature points as a cloud with normals (X_WC and source from `like`).
PointCloud features_to_cloud(const SurfaceFeatures& features, const PointCloud& like);

// FPFH of the points with the given unit normals, over `radius` (fpfh.cc:
// PCL's pair features, histograms accumulated here). Each of the three
// 11-bin sub-histograms sums to 100; a point without neighbours gets zeros.
// threads: 0 = all hardware threads; results do not depend on it.
std::vector<FpfhHistogram> compute_fpfh(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<Eigen::Vector3f>& normals,
                                        double radius, int threads);

}  // namespace gengrasp
