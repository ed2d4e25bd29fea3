// The antipodal von Mises-Fisher distribution on S^3 (Eq. 5): Bessel
// functions, normaliser, integration to one, sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "core/density/vmf.h"

using namespace gengrasp;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A quaternion at "angle" t = mu.q from mu: q = t mu + sqrt(1 - t^2) v, v uniform
// on the unit sphere orthogonal to mu.
Eigen::Quaterniond at_dot(const Eigen::Quaterniond& mu, double t, Rng& rng) {
  const Eigen::Vector4d m(mu.w(), mu.x(), mu.y(), mu.z());
  Eigen::Vector4d v(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  v -= v.dot(m) * m;
  v.normalize();
  const Eigen::Vector4d x = t * m + std::sqrt(std::max(0.0, 1 - t * t)) * v;
  return Eigen::Quaterniond(x[0], x[1], x[2], x[3]);
}

// Monte Carlo estimate of the integral of Theta over S^3, importance-sampled:
// t = 1 - s with s ~ Exp(k) truncated to [0, 1], a random sign, the rest
// uniform. Proposal density on S^3: g(t) / (4 pi sqrt(1 - t^2)) / 2.
double integral_importance(const Eigen::Quaterniond& mu, double kappa, int n, Rng& rng) {
  double sum = 0;
  const double z = 1 - std::exp(-kappa);  // truncation of Exp(kappa) to [0, 1]
  for (int i = 0; i < n; ++i) {
    const double s = -std::log1p(-rng.uniform() * z) / kappa;
    const double t = 1 - s;
    const double g_t = kappa * std::exp(-kappa * s) / z;
    Eigen::Quaterniond q = at_dot(mu, t, rng);
    if (rng.uniform() < 0.5) q.coeffs() *= -1.0;
    const double g = g_t / (4 * kPi * std::sqrt(std::max(1e-300, 1 - t * t))) / 2;
    sum += antipodal_vmf_pdf(q, mu, kappa) / g;
  }
  return sum / n;
}

}  // namespace

TEST(Vmf, BesselMatchesStandardLibrary) {
  for (int nu = 0; nu <= 2; ++nu)
    for (double x : {1e-4, 0.3, 1.0, 4.0, 12.0, 29.99, 30.01, 45.0, 120.0, 400.0, 700.0}) {
      const double expected = std::log(std::cyl_bessel_i(static_cast<double>(nu), x)) - x;
      EXPECT_NEAR(log_bessel_i_scaled(nu, x), expected, 1e-11 * std::max(1.0, std::abs(expected)))
          << "nu " << nu << " x " << x;
    }
  EXPECT_EQ(log_bessel_i_scaled(0, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(log_bessel_i_scaled(1, 0.0)));
}

TEST(Vmf, NormaliserIsStableForLargeKappa) {
  EXPECT_NEAR(vmf_log_normaliser(0.0), -std::log(2 * kPi * kPi), 1e-15);
  EXPECT_NEAR(vmf_log_normaliser(1e-9), -std::log(2 * kPi * kPi), 1e-12);  // uniform limit
  for (double k : {1e3, 1e5, 1e8}) {
    const double v = vmf_log_normaliser(k);
    ASSERT_TRUE(std::isfinite(v));
    // Leading terms: log k - log 4pi^2 - k + log sqrt(2 pi k) + 3 / (8k).
    const double approx = std::log(k) - std::log(4 * kPi * kPi) - k + 0.5 * std::log(2 * kPi * k) + 3 / (8 * k);
    EXPECT_NEAR(v, approx, 1e-6 * std::abs(v));
  }
  // The density at its mode is finite even when e^k overflows.
  const Eigen::Quaterniond mu(0.5, 0.5, 0.5, 0.5);
  EXPECT_TRUE(std::isfinite(antipodal_vmf_log_pdf(mu, mu, 1e6)));
  EXPECT_GT(antipodal_vmf_log_pdf(mu, mu, 1e6), 0);
}

TEST(Vmf, IntegratesToOneSmallKappaUniformSampling) {
  Rng rng(1);
  const Eigen::Quaterniond mu = Eigen::Quaterniond(0.3, -0.4, 0.5, 0.7).normalized();
  for (double kappa : {0.0, 0.5, 2.0, 8.0}) {
    const int n = 400000;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += antipodal_vmf_pdf(random_unit_quaternion(rng), mu, kappa);
    const double integral = sum / n * 2 * kPi * kPi;  // area of S^3
    EXPECT_NEAR(integral, 1.0, 0.01) << kappa;
  }
}

TEST(Vmf, IntegratesToOneLargeKappaImportanceSampling) {
  Rng rng(2);
  const Eigen::Quaterniond mu = Eigen::Quaterniond(-0.1, 0.9, 0.2, 0.3).normalized();
  for (double kappa : {20.0, 100.0, 1000.0, 1e5}) EXPECT_NEAR(integral_importance(mu, kappa, 200000, rng), 1.0, 0.01) << kappa;
}

TEST(Vmf, AntipodalSymmetry) {
  Rng rng(3);
  const Eigen::Quaterniond mu = random_unit_quaternion(rng);
  for (int i = 0; i < 100; ++i) {
    Eigen::Quaterniond q = random_unit_quaternion(rng), nq = q;
    nq.coeffs() *= -1.0;
    EXPECT_NEAR(antipodal_vmf_log_pdf(q, mu, 30), antipodal_vmf_log_pdf(nq, mu, 30), 1e-12);
  }
}

TEST(Vmf, SamplesHaveTheMeanResultantLengthOfTheirConcentration) {
  Rng rng(4);
  const Eigen::Quaterniond mu = Eigen::Quaterniond(0.2, 0.1, -0.9, 0.3).normalized();
  for (double kappa : {0.5, 3.0, 20.0, 100.0, 1000.0, 1e5}) {
    const int n = 100000;
    double s = 0, s2 = 0, abs_sum = 0;
    int positive = 0;
    for (int i = 0; i < n; ++i) {
      const double t = mu.dot(sample_vmf(mu, kappa, rng));
      s += t;
      s2 += t * t;
      const Eigen::Quaterniond a = sample_antipodal_vmf(mu, kappa, rng);
      abs_sum += std::abs(a.dot(mu));
      positive += a.dot(mu) > 0;
      ASSERT_NEAR(a.norm(), 1.0, 1e-12);
    }
    const double mean = s / n, sd = std::sqrt(std::max(1e-30, s2 / n - mean * mean));
    const double expected = vmf_mean_resultant_length(kappa);
    EXPECT_NEAR(mean, expected, 5 * sd / std::sqrt(n) + 1e-12) << kappa;
    if (kappa >= 20) {
      EXPECT_NEAR(abs_sum / n, expected, 5 * sd / std::sqrt(n) + 1e-6) << kappa;
    }
    EXPECT_NEAR(positive, n / 2, 5 * std::sqrt(n / 4.0));  // random signs
  }
  // Small and large concentration limits of A_4.
  EXPECT_NEAR(vmf_mean_resultant_length(1e-3), 1e-3 / 4, 1e-8);
  EXPECT_NEAR(vmf_mean_resultant_length(1e4), 1 - 3 / (2 * 1e4), 1e-7);
}

TEST(Vmf, SamplesFollowTheDensityOfTheirDotProduct) {
  // The marginal of t = mu.q under vMF is proportional to e^{k t} sqrt(1 - t^2):
  // compare the sample histogram with it.
  Rng rng(5);
  const Eigen::Quaterniond mu = Eigen::Quaterniond::Identity();
  const double kappa = 4.0;
  const int bins = 20, n = 200000;
  std::vector<double> hist(bins, 0), expect(bins, 0);
  for (int i = 0; i < n; ++i) {
    const double t = mu.dot(sample_vmf(mu, kappa, rng));
    hist[std::min(bins - 1, static_cast<int>((t + 1) / 2 * bins))] += 1;
  }
  double total = 0;
  for (int b = 0; b < bins; ++b) {
    for (int k = 0; k < 100; ++k) {  // midpoint rule within the bin
      const double t = -1 + (b + (k + 0.5) / 100) * 2.0 / bins;
      expect[b] += std::exp(kappa * t) * std::sqrt(1 - t * t);
    }
    total += expect[b];
  }
  for (int b = 0; b < bins; ++b) {
    const double e = expect[b] / total * n;
    EXPECT_NEAR(hist[b], e, 5 * std::sqrt(e) + 5) << b;
  }
}

TEST(Vmf, KappaForRotationStddev) {
  // With k = 4 / sigma^2 the rotation vector of mu^-1 q has ~sigma per axis.
  Rng rng(6);
  const double sigma = 0.1, kappa = vmf_kappa_for_rotation_stddev(sigma);
  const Eigen::Quaterniond mu = random_unit_quaternion(rng);
  double s2 = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const Eigen::AngleAxisd aa(mu.conjugate() * sample_vmf(mu, kappa, rng));
    const double angle = aa.angle() > kPi ? 2 * kPi - aa.angle() : aa.angle();
    s2 += angle * angle;
  }
  EXPECT_NEAR(std::sqrt(s2 / n / 3), sigma, 0.05 * sigma);
}
