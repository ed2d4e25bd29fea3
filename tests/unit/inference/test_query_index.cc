#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../expect_error.h"
#include "core/common/random.h"
#include "core/density/kernel_density.h"
#include "core/density/vmf.h"
#include "core/inference/query_index.h"

using namespace gengrasp;

namespace {

// A query density like Alg. 2's: kernels in a few clusters, each cluster's
// orientations spread about its own, weights uneven.
KernelDensity make_density(double kappa, int n = 3000, std::uint64_t seed = 3) {
  Rng rng(seed);
  KernelDensity d(0);
  for (int i = 0; i < n; ++i) {
    const int cluster = static_cast<int>(rng.index(4));
    const Eigen::Vector3d c(0.05 * cluster, 0.02 * (cluster % 2), -0.03 * cluster);
    const Eigen::Vector3d p = c + 0.01 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7 * cluster, Eigen::Vector3d::UnitX()));
    const Eigen::Quaterniond q = sample_antipodal_vmf(q0, 30.0, rng);
    d.add(p, q, nullptr, std::exp(-3.0 * rng.uniform()));
  }
  KernelBandwidth bw;
  bw.sigma_p = 0.005;
  bw.kappa = kappa;
  DensityCutoffs cut;
  cut.position_sigmas = 3.0;
  cut.orientation_log = 4.5;
  d.finalize(bw, cut);
  return d;
}

// log_pdf of the index against KernelDensity's at poses near kernels, between
// them and far away: the same kernels are summed, so only rounding differs.
void expect_same_as_density(const KernelDensity& d, const QueryDensityIndex& index, int probes) {
  Rng rng(11);
  int finite = 0;
  for (int i = 0; i < probes; ++i) {
    const std::size_t j = d.sample_kernel(rng);
    const double spread = i % 3 == 0 ? 0.002 : (i % 3 == 1 ? 0.008 : 0.05);
    const Eigen::Vector3d p = d.position(j) + spread * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Quaterniond q = i % 2 ? sample_antipodal_vmf(d.orientation(j), 20.0, rng) : random_unit_quaternion(rng);
    const double a = d.log_pdf_pose(p, q), b = index.log_pdf(p, q);
    if (std::isinf(a)) {
      EXPECT_TRUE(std::isinf(b) && b < 0) << i;
      continue;
    }
    ++finite;
    EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a))) << i;
    // The rotation-matrix form gives the same value.
    EXPECT_NEAR(b, index.log_pdf(p, q.toRotationMatrix()), 1e-12 * std::max(1.0, std::abs(a))) << i;
  }
  EXPECT_GT(finite, probes / 4);
}

}  // namespace

TEST(QueryDensityIndex, SumsExactlyTheKernelsTheDensitySums) {
  const KernelDensity d = make_density(vmf_kappa_for_rotation_stddev(0.3));
  const QueryDensityIndex index(d);
  EXPECT_EQ(index.size(), d.size());
  expect_same_as_density(d, index, 3000);
}

TEST(QueryDensityIndex, BroadOrientationsAndACoarseGrid) {
  // kappa small: the antipodal factor is not flat and no orientation is cut off.
  const KernelDensity broad = make_density(2.0, 1500, 5);
  expect_same_as_density(broad, QueryDensityIndex(broad), 1500);
  // A grid capped at a few cells grows its cells and stays exact.
  const KernelDensity d = make_density(vmf_kappa_for_rotation_stddev(0.3), 1500, 7);
  const QueryDensityIndex coarse(d, 64);
  EXPECT_GT(coarse.cell_size(), QueryDensityIndex(d).cell_size());
  expect_same_as_density(d, coarse, 1500);
}

TEST(QueryDensityIndex, CountsWhatAnEvaluationVisits) {
  const KernelDensity d = make_density(vmf_kappa_for_rotation_stddev(0.3));
  const QueryDensityIndex index(d);
  QueryIndexStats stats;
  const double v = index.log_pdf(d.position(0), d.orientation(0), &stats);
  EXPECT_NEAR(v, d.log_pdf_pose(d.position(0), d.orientation(0)), 1e-12 * std::max(1.0, std::abs(v)));
  EXPECT_GE(stats.summed, 1);
  EXPECT_LE(stats.summed, stats.candidates);
  EXPECT_LE(stats.candidates, stats.visited);
  EXPECT_LT(stats.visited, static_cast<long>(d.size()));  // the grid skips most kernels
  // Far from every kernel: nothing to sum, -inf, and no row visited.
  QueryIndexStats far;
  EXPECT_EQ(index.log_pdf(Eigen::Vector3d(5, 5, 5), Eigen::Quaterniond::Identity(), &far), -INFINITY);
  EXPECT_EQ(far.rows, 0);
}

// log_pdf_bound bounds log_pdf from above at every pose (the annealing loop's
// early rejection relies on it), is not wildly loose at the kernels, and is
// -inf where no kernel is within reach.
TEST(QueryDensityIndex, BoundHoldsAtEveryPose) {
  for (const double kappa : {vmf_kappa_for_rotation_stddev(0.3), 2.0}) {
    const KernelDensity d = make_density(kappa, 2000, 9);
    for (const std::size_t max_cells : {std::size_t(1) << 20, std::size_t(64)}) {
      const QueryDensityIndex index(d, max_cells);
      Rng rng(13);
      double worst_slack_at_kernels = 0;
      for (int i = 0; i < 4000; ++i) {
        const std::size_t j = d.sample_kernel(rng);
        const double spread = i % 3 == 0 ? 0.0 : (i % 3 == 1 ? 0.008 : 0.05);
        const Eigen::Vector3d p = d.position(j) + spread * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        const Eigen::Quaterniond q = i % 2 ? d.orientation(j) : random_unit_quaternion(rng);
        const double v = index.log_pdf(p, q), b = index.log_pdf_bound(p);
        EXPECT_GE(b, v) << i;
        EXPECT_LE(b, index.max_log_pdf_bound()) << i;
        if (spread == 0.0 && i % 2) worst_slack_at_kernels = std::max(worst_slack_at_kernels, b - v);
      }
      EXPECT_LT(worst_slack_at_kernels, 12.0);
      EXPECT_EQ(index.log_pdf_bound(Eigen::Vector3d(5, 5, 5)), -INFINITY);
    }
  }
}

TEST(QueryDensityIndex, RefusesDensitiesItCannotIndex) {
  KernelDensity unfinalised(0);
  unfinalised.add(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), nullptr);
  EXPECT_THROW_MESSAGE(QueryDensityIndex{unfinalised}, std::invalid_argument, "needs a finalised density over poses only");
  KernelDensity with_descriptor(2);
  const float r[2] = {0, 0};
  with_descriptor.add(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), r);
  with_descriptor.finalize(KernelBandwidth{});
  EXPECT_THROW_MESSAGE(QueryDensityIndex{with_descriptor}, std::invalid_argument, "needs a finalised density over poses only");
  const QueryDensityIndex empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.log_pdf(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()), -INFINITY);
}
