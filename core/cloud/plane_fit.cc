#include "core/cloud/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/cloud/point_cloud.h"

namespace gengrasp {
namespace {

// Least-squares plane through points (PCA: the normal is the direction of least variance).
bool refine_plane(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& inliers,
                  Eigen::Vector4d& plane) {
  if (inliers.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : inliers) mean += points[i].cast<double>();
  mean /= static_cast<double>(inliers.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int i : inliers) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.dot(plane.head<3>()) < 0) n = -n;  // keep the hypothesis' orientation
  plane << n, -n.dot(mean);
  return true;
}

void collect_inliers(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector4d& plane,
                     double threshold, std::vector<int>& out) {
  out.clear();
  const Eigen::Vector3f n = plane.head<3>().cast<float>();
  const float d = static_cast<float>(plane[3]), t = static_cast<float>(threshold);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::abs(n.dot(points[i]) + d) <= t) out.push_back(static_cast<int>(i));
}

}  // namespace

PlaneFit fit_plane_ransac(const std::vector<Eigen::Vector3f>& points, const PlaneFitParams& params,
                          Rng& rng) {
  PlaneFit fit;
  std::vector<int> finite;
  finite.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (is_finite_point(points[i])) finite.push_back(static_cast<int>(i));
  if (finite.size() < 3) return fit;
  // Hypotheses are scored on a random sample; the winner is re-scored on all points.
  std::vector<Eigen::Vector3f> sample;
  const std::size_t m = std::min(params.score_sample, finite.size());
  sample.reserve(m);
  for (std::size_t k = 0; k < m; ++k)
    sample.push_back(points[finite[m == finite.size() ? k : rng.index(finite.size())]]);
  const float t = static_cast<float>(params.threshold);
  std::size_t best_count = 0;
  Eigen::Vector4d best = Eigen::Vector4d::Zero();
  double needed = params.max_iterations;
  for (int it = 0; it < params.max_iterations && it < needed; ++it) {
    const Eigen::Vector3f a = points[finite[rng.index(finite.size())]];
    const Eigen::Vector3f b = points[finite[rng.index(finite.size())]];
    const Eigen::Vector3f c = points[finite[rng.index(finite.size())]];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    if (!(len > 1e-12f)) continue;
    n /= len;
    const float d = -n.dot(a);
    std::size_t count = 0;
    for (const Eigen::Vector3f& p : sample) count += std::abs(n.dot(p) + d) <= t;
    if (count <= best_count) continue;
    best_count = count;
    best << n.cast<double>(), static_cast<double>(d);
    const double w = static_cast<double>(count) / static_cast<double>(sample.size());
    const double miss = 1.0 - w * w * w;
    needed = miss <= 0 ? 0 : std::log(1.0 - params.confidence) / std::log(std::max(miss, 1e-12));
  }
  if (best_count < 3) return fit;
  collect_inliers(points, best, params.threshold, fit.inliers);
  for (int round = 0; round < 2; ++round) {
    Eigen::Vector4d refined = best;
    if (!refine_plane(points, fit.inliers, refined)) break;
    std::vector<int> again;
    collect_inliers(points, refined, params.threshold, again);
    if (again.size() < fit.inliers.size()) break;  // refinement must not lose support
    best = refined;
    fit.inliers.swap(again);
  }
  fit.found = true;
  fit.coefficients = best;
  return fit;
}

}  // namespace gengrasp
