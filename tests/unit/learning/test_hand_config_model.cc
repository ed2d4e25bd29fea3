#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/learning/hand_config_model.h"

using namespace gengrasp;

namespace {
HandConfigModel make_model(const HandConfigParams& p = {}) {
  Eigen::VectorXd hg(3), ht(3);
  hg << 0.8, 0.5, 0.2;
  ht << 0.3, 0.1, 0.0;
  return HandConfigModel(hg, ht, p);
}
}  // namespace

TEST(HandConfigModel, ConfigurationsAlongGamma) {
  const HandConfigModel m = make_model();
  EXPECT_TRUE(m.config_at(0).isApprox(m.grasp()));
  EXPECT_TRUE(m.config_at(1).isApprox(m.approach()));
  // gamma = -0.5 squeezes past the grasp: h^g + 0.5 (h^g - h^t).
  Eigen::VectorXd squeeze(3);
  squeeze << 1.05, 0.7, 0.3;
  EXPECT_TRUE(m.config_at(-0.5).isApprox(squeeze));
  EXPECT_DOUBLE_EQ(m.kernel_gamma(0), -1.0);
  EXPECT_DOUBLE_EQ(m.kernel_gamma(999), 1.0);
}

TEST(HandConfigModel, WeightsFollowEq26) {
  const HandConfigModel m = make_model();
  // w(gamma) proportional to exp(-alpha gamma^2 L^2), L^2 = 0.25 + 0.16 + 0.04 = 0.45.
  const double L2 = 0.45;
  double total = 0;
  for (int j = 0; j < 1000; ++j) total += m.kernel_weight(j);
  EXPECT_NEAR(total, 1.0, 1e-12);
  const int j0 = 0, j1 = 600;
  const double g0 = m.kernel_gamma(j0), g1 = m.kernel_gamma(j1);
  EXPECT_NEAR(std::log(m.kernel_weight(j1) / m.kernel_weight(j0)),
              -100.0 * L2 * (g1 * g1 - g0 * g0), 1e-9);
  // Symmetric around gamma = 0 (the grasp itself weighs most).
  EXPECT_NEAR(m.kernel_weight(100), m.kernel_weight(899), 1e-15);
  EXPECT_GT(m.kernel_weight(500), m.kernel_weight(600));
}

TEST(HandConfigModel, FastDensityMatchesBruteForce) {
  const HandConfigModel m = make_model();
  Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd h = m.config_at(rng.uniform(-1.2, 1.2));
    for (int d = 0; d < 3; ++d) h[d] += 0.02 * rng.normal();
    EXPECT_NEAR(m.log_density(h), m.log_density_brute_force(h), 1e-6) << i;
  }
  // Density peaks at the grasp and falls towards the approach.
  EXPECT_GT(m.log_density(m.grasp()), m.log_density(m.config_at(0.3)));
}

TEST(HandConfigModel, SamplesStayNearTheLineAndInLimits) {
  const HandConfigModel m = make_model();
  Rng rng(9);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, 0.0), hi = Eigen::VectorXd::Constant(3, 0.9);
  double mean_gamma = 0;
  const int n = 4000;
  const Eigen::VectorXd dir = m.approach() - m.grasp();
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd h = m.sample(rng, &lo, &hi);
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(h[d], 0.0);
      EXPECT_LE(h[d], 0.9);
    }
    mean_gamma += (h - m.grasp()).dot(dir) / dir.squaredNorm();
  }
  // Weights are symmetric in gamma, so samples centre on the grasp (clamping
  // shifts them a little: allow 0.02).
  EXPECT_NEAR(mean_gamma / n, 0.0, 0.02);
}

TEST(HandConfigModel, DegenerateApproachEqualsGrasp) {
  Eigen::VectorXd h(2);
  h << 0.1, 0.2;
  const HandConfigModel m(h, h);
  EXPECT_NEAR(m.log_density(h), m.log_density_brute_force(h), 1e-9);
  EXPECT_TRUE(std::isfinite(m.log_density(h + Eigen::VectorXd::Constant(2, 1.0))));
}

TEST(HandConfigModel, DensityIsExactToRoundingForShortAndLongLines) {
  // Short lines (kernels dense against sigma: the Euler-Maclaurin sum) and long
  // ones (the kernel-by-kernel sum), at configurations on, beside and past the
  // ends of the line: the density agrees with the sum over every kernel.
  Rng rng(17);
  for (double length : {1e-4, 0.014, 0.1, 0.3, 1.0, 3.0}) {
    for (int dim : {2, 15}) {
      Eigen::VectorXd hg(dim), dir(dim);
      for (int d = 0; d < dim; ++d) hg[d] = rng.uniform(-1, 1), dir[d] = rng.normal();
      const HandConfigModel m(hg, hg + length * dir.normalized());
      for (int i = 0; i < 60; ++i) {
        Eigen::VectorXd h = m.config_at(rng.uniform(-1.5, 1.5));
        for (int d = 0; d < dim; ++d) h[d] += 0.01 * (i % 3) * rng.normal();
        const double exact = m.log_density_brute_force(h);
        if (exact < -600) continue;  // the reference's weights underflow there
        EXPECT_NEAR(m.log_density(h), exact, 1e-10 * std::max(1.0, std::abs(exact))) << length << " " << dim << " " << i;
      }
    }
  }
}
