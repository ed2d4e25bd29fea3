// The dominant plane of a cloud by RANSAC, refined by least squares (PCA).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/common/random.h"

namespace gengrasp {

struct PlaneFitParams {
  double threshold = 0.01;        // m: a point within this distance is an inlier
  int max_iterations = 1000;      // RANSAC hypotheses at most (fewer once confident)
  double confidence = 0.999;      // stop when the best plane is this likely found
  std::size_t score_sample = 20000;  // hypotheses are scored on this many random points
};

struct PlaneFit {
  bool found = false;
  Eigen::Vector4d coefficients = Eigen::Vector4d::Zero();  // (n, d): n.p + d = 0, |n| = 1
  std::vector<int> inliers;                                // indices within threshold

  double signed_distance(const Eigen::Vector3d& p) const {
    return coefficients.head<3>().dot(p) + coefficients[3];
  }
};

// Fits the plane with the most inliers among the finite `points`. `found` is
// false when fewer than 3 points are given or every sample is degenerate.
PlaneFit fit_plane_ransac(const std::vector<Eigen::Vector3f>& points, const PlaneFitParams& params,
                          Rng& rng);

}  // namespace gengrasp
