#include <gtest/gtest.h>

#include <set>

#include "core/common/random.h"
#include "core/learning/affinity_propagation.h"

using namespace gengrasp;

static Eigen::MatrixXd negative_squared_distances(const std::vector<Eigen::Vector2d>& pts) {
  const int n = static_cast<int>(pts.size());
  Eigen::MatrixXd S(n, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) S(i, k) = -(pts[i] - pts[k]).squaredNorm();
  return S;
}

TEST(AffinityPropagation, ThreeCollinearPointsPickTheMiddle) {
  // S(0,1) = S(1,2) = -1, S(0,2) = -4; with preference -10 one cluster is best and
  // its exemplar is the point with the largest total similarity: the middle one.
  const Eigen::MatrixXd S = negative_squared_distances({{0, 0}, {1, 0}, {2, 0}});
  AffinityPropagationParams p;
  p.preference_mode = PreferenceMode::kValue;
  p.preference = -10;
  Rng rng(1);
  const auto r = affinity_propagation(S, p, rng);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.exemplars, std::vector<int>({1}));
  EXPECT_EQ(r.assignment, std::vector<int>({0, 0, 0}));
}

TEST(AffinityPropagation, HighPreferenceMakesEveryPointAnExemplar) {
  const Eigen::MatrixXd S = negative_squared_distances({{0, 0}, {1, 0}, {2, 0}});
  AffinityPropagationParams p;
  p.preference_mode = PreferenceMode::kValue;
  p.preference = -0.1;
  Rng rng(1);
  const auto r = affinity_propagation(S, p, rng);
  EXPECT_EQ(r.exemplars, std::vector<int>({0, 1, 2}));
  EXPECT_EQ(r.assignment, std::vector<int>({0, 1, 2}));
}

TEST(AffinityPropagation, RecoversWellSeparatedClusters) {
  Rng rng(42);
  const std::vector<Eigen::Vector2d> centres = {{0, 0}, {10, 0}, {0, 10}, {10, 10}};
  std::vector<Eigen::Vector2d> pts;
  std::vector<int> truth;
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < 15; ++i) {
      pts.push_back(centres[c] + Eigen::Vector2d(rng.normal(), rng.normal()) * 0.5);
      truth.push_back(c);
    }
  const auto r = affinity_propagation(negative_squared_distances(pts), {}, rng);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.exemplars.size(), 4u);
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = 0; j < pts.size(); ++j)
      EXPECT_EQ(truth[i] == truth[j], r.assignment[i] == r.assignment[j]) << i << " " << j;
  // Each exemplar belongs to its own cluster and is assigned to itself.
  for (size_t c = 0; c < r.exemplars.size(); ++c)
    EXPECT_EQ(r.assignment[static_cast<size_t>(r.exemplars[c])], static_cast<int>(c));
}

TEST(AffinityPropagation, MedianPreferenceAndDeterminism) {
  const Eigen::MatrixXd S = negative_squared_distances({{0, 0}, {1, 0}, {3, 0}});
  // Off-diagonal similarities: -1, -1, -9, -9, -4, -4 -> median of six = (-4 + -4) / 2.
  EXPECT_DOUBLE_EQ(choose_preference(S, {}), -4.0);
  AffinityPropagationParams p;
  p.preference_mode = PreferenceMode::kMinimum;
  EXPECT_DOUBLE_EQ(choose_preference(S, p), -9.0);
  Rng a(5), b(5);
  const auto ra = affinity_propagation(S, {}, a), rb = affinity_propagation(S, {}, b);
  EXPECT_EQ(ra.exemplars, rb.exemplars);
  EXPECT_EQ(ra.iterations, rb.iterations);
}

TEST(AffinityPropagation, EdgeCases) {
  Rng rng(1);
  EXPECT_TRUE(affinity_propagation(Eigen::MatrixXd(0, 0), {}, rng).exemplars.empty());
  const auto one = affinity_propagation(Eigen::MatrixXd::Zero(1, 1), {}, rng);
  EXPECT_EQ(one.exemplars, std::vector<int>({0}));
  // Identical points: one cluster.
  const auto same = affinity_propagation(Eigen::MatrixXd::Zero(5, 5), {}, rng);
  std::set<int> labels(same.assignment.begin(), same.assignment.end());
  EXPECT_GE(same.exemplars.size(), 1u);
  EXPECT_EQ(labels.size(), same.exemplars.size());
}
