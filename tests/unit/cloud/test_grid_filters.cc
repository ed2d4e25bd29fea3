// The grid-based outlier removal and Euclidean clustering against brute-force
// references of the same definitions (PCL's StatisticalOutlierRemoval rule and
// EuclideanClusterExtraction), on clouds like a cropped depth view: a sampled
// surface, a second object, sparse noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/cloud/cloud_filters.h"
#include "core/common/random.h"

using namespace gengrasp;

namespace {

PointCloud view_like_cloud(std::uint64_t seed) {
  Rng rng(seed);
  PointCloud c;
  // A curved sheet (the visible side of a cylinder), 3 mm spacing with noise.
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 30; ++j) {
      const double a = -1.2 + 2.4 * i / 39.0;
      c.points.emplace_back(0.04 * std::sin(a) + rng.normal(0, 0.0005), 0.04 * std::cos(a) + rng.normal(0, 0.0005),
                            0.003 * j + rng.normal(0, 0.0005));
    }
  // A small box face 5 cm away, and sparse noise around both.
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 12; ++j) c.points.emplace_back(0.12 + 0.003 * i, 0.0, 0.003 * j);
  for (int i = 0; i < 60; ++i)
    c.points.emplace_back(rng.uniform(-0.1, 0.2), rng.uniform(-0.1, 0.1), rng.uniform(0.0, 0.15));
  c.points.emplace_back(std::nanf(""), 0.f, 0.f);
  make_unorganised(c);
  return c;
}

// PCL's rule by brute force: mean distance to the k nearest others, kept when
// <= mean + stddev * sample standard deviation.
std::vector<Eigen::Vector3f> outliers_removed_brute_force(const std::vector<Eigen::Vector3f>& pts,
                                                          const OutlierParams& p) {
  const std::size_t n = pts.size();
  std::vector<double> score(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) d.push_back((pts[i] - pts[j]).cast<double>().norm());
    std::sort(d.begin(), d.end());
    score[i] = std::accumulate(d.begin(), d.begin() + p.neighbours, 0.0) / p.neighbours;
  }
  const double mean = std::accumulate(score.begin(), score.end(), 0.0) / n;
  double var = 0.0;
  for (double s : score) var += (s - mean) * (s - mean);
  const double threshold = mean + p.stddev * std::sqrt(var / (n - 1));
  std::vector<Eigen::Vector3f> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (score[i] <= threshold) kept.push_back(pts[i]);
  return kept;
}

// Single-linkage components by brute force, sizes sorted largest first.
std::vector<std::size_t> cluster_sizes_brute_force(const std::vector<Eigen::Vector3f>& pts, double tol, int min_size) {
  const std::size_t n = pts.size();
  std::vector<int> label(n, -1);
  std::vector<std::size_t> sizes;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::vector<std::size_t> stack{s};
    label[s] = static_cast<int>(sizes.size());
    std::size_t size = 0;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      for (std::size_t j = 0; j < n; ++j)
        if (label[j] < 0 && (pts[i] - pts[j]).norm() <= tol) label[j] = label[s], stack.push_back(j);
    }
    sizes.push_back(size);
  }
  std::vector<std::size_t> kept;
  for (std::size_t z : sizes)
    if (static_cast<int>(z) >= min_size) kept.push_back(z);
  std::sort(kept.rbegin(), kept.rend());
  return kept;
}

}  // namespace

TEST(GridFilters, OutlierRemovalMatchesTheBruteForceRule) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PointCloud c = view_like_cloud(seed);
    OutlierParams p;
    const PointCloud kept = remove_statistical_outliers(c, p);
    const std::vector<Eigen::Vector3f> expected = outliers_removed_brute_force(finite_points(c).points, p);
    ASSERT_EQ(kept.size(), expected.size()) << "seed " << seed;
    for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept.points[i], expected[i]);
    EXPECT_LT(kept.size(), finite_points(c).size());  // some of the noise goes
    EXPECT_GT(kept.size(), 1300u);                    // the surfaces stay
  }
}

TEST(GridFilters, OutlierRemovalWithFewPointsOrLargeK) {
  PointCloud c;
  for (int i = 0; i < 30; ++i) c.points.emplace_back(0.01f * i, 0.f, 0.f);
  c.points.emplace_back(5.f, 5.f, 5.f);  // far away: the grid must widen its search
  make_unorganised(c);
  OutlierParams p;
  p.neighbours = 25;
  const PointCloud kept = remove_statistical_outliers(c, p);
  const std::vector<Eigen::Vector3f> expected = outliers_removed_brute_force(c.points, p);
  ASSERT_EQ(kept.size(), expected.size());
  EXPECT_EQ(kept.size(), 30u);
}

TEST(GridFilters, EuclideanClustersMatchTheBruteForceComponents) {
  const PointCloud c = view_like_cloud(4);
  ClusterParams p;
  p.tolerance = 0.006;
  p.min_size = 10;
  const auto clusters = euclidean_clusters(c, p);
  const auto expected = cluster_sizes_brute_force(finite_points(c).points, p.tolerance, p.min_size);
  ASSERT_EQ(clusters.size(), expected.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) EXPECT_EQ(clusters[k].size(), expected[k]);
  ASSERT_GE(clusters.size(), 2u);
  EXPECT_GE(clusters[0].size(), 1200u);  // the sheet (with any noise point within reach)
  EXPECT_LE(clusters[0].size(), 1210u);
  EXPECT_GE(clusters[1].size(), 180u);   // the box face
  EXPECT_LE(clusters[1].size(), 190u);
  // Indices are into the input (the NaN point is last and never listed), sorted.
  for (const auto& cl : clusters) {
    EXPECT_TRUE(std::is_sorted(cl.begin(), cl.end()));
    EXPECT_LT(cl.back(), static_cast<int>(c.size()) - 1);
  }
  p.max_size = 1000;  // the sheet is now too large
  EXPECT_EQ(euclidean_clusters(c, p).front().size(), clusters[1].size());
}
