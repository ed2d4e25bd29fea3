// Kernel densities over SE(3) x R^Nr (Eqs. 2-7): against the exact sum,
// normalisation, invariance, sampling, marginals and conditionals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "../expect_error.h"
#include "core/common/pose.h"
#include "core/density/kernel_density.h"
#include "core/density/vmf.h"

using namespace gengrasp;

namespace {

constexpr double kPi = 3.14159265358979323846;

// N kernels on a 10 cm sphere, frames from the surface, descriptor (x, y) of the position.
KernelDensity surface_density(int n, Rng& rng, int nr = 2) {
  KernelDensity d(nr);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const float r[2] = {static_cast<float>(10 * u.x()), static_cast<float>(10 * u.y())};
    d.add(0.1 * u + Eigen::Vector3d(0.3, 0, 0.5), random_unit_quaternion(rng), r, 0.5 + rng.uniform());
  }
  d.finalize(KernelBandwidth{0.01, 50.0, 1.5});
  return d;
}

}  // namespace

TEST(KernelDensity, MatchesTheExactSumWithinTheCutoffError) {
  Rng rng(1);
  const KernelDensity d = surface_density(2000, rng);
  double sum_w = 0;
  for (std::size_t i = 0; i < d.size(); ++i) sum_w += d.weight(i);
  EXPECT_NEAR(sum_w, 1.0, 1e-12);  // Eq. 2: weights normalised
  // A skipped kernel is below e^-8 of the kernel peak in one factor, so the
  // absolute error is below e^-8 times the peak (weights sum to one).
  const KernelBandwidth& bw = d.bandwidth();
  const double peak = std::pow(2 * kPi * bw.sigma_p * bw.sigma_p, -1.5) *
                      std::exp(vmf_log_normaliser(bw.kappa) + bw.kappa) /
                      (2 * kPi * bw.sigma_r * bw.sigma_r);
  for (int i = 0; i < 300; ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    float r[2];
    d.sample(rng, &p, &q, r);  // queries where the density lives
    const double exact = std::exp(d.log_pdf_exact(p, q, r)), fast = d.pdf(p, q, r);
    ASSERT_GT(fast, 0);
    EXPECT_LE(fast, exact * (1 + 1e-12));  // cut-offs only remove mass
    EXPECT_LE(exact - fast, std::exp(-8.0) * peak) << i;
    EXPECT_NEAR(std::log(fast), d.log_pdf(p, q, r), 1e-9);
  }
  // Without cut-offs worth the name, the indexed sum is the exact sum.
  KernelDensity wide = d;
  DensityCutoffs loose;
  loose.position_sigmas = 40;
  loose.orientation_log = 1e9;
  loose.descriptor_sigmas = 1e4;
  wide.finalize(bw, loose);
  for (int i = 0; i < 20; ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    float r[2];
    d.sample(rng, &p, &q, r);
    EXPECT_NEAR(wide.log_pdf(p, q, r), d.log_pdf_exact(p, q, r), 1e-9);
  }
  // Far from every kernel: zero, not NaN.
  const float r[2] = {0, 0};
  EXPECT_EQ(d.pdf(Eigen::Vector3d(5, 5, 5), Eigen::Quaterniond::Identity(), r), 0.0);
  EXPECT_TRUE(std::isinf(d.log_pdf(Eigen::Vector3d(5, 5, 5), Eigen::Quaterniond::Identity(), r)));
}

TEST(KernelDensity, IntegratesToOneOverPoseSpace) {
  // Monte Carlo over a box (positions) x S^3 (orientations), pose-only density.
  Rng rng(2);
  KernelDensity d(0);
  const Eigen::Vector3d centres[3] = {{0, 0, 0}, {0.05, 0.02, 0}, {-0.03, 0.04, 0.01}};
  for (int k = 0; k < 3; ++k) d.add(centres[k], random_unit_quaternion(rng), nullptr, k + 1.0);
  d.finalize(KernelBandwidth{0.02, 1.5, 1.0});
  const Eigen::Vector3d lo(-0.15, -0.13, -0.11), hi(0.17, 0.16, 0.12);
  const double volume = (hi - lo).prod() * 2 * kPi * kPi;
  const int n = 400000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
    sum += d.pdf_pose(p, random_unit_quaternion(rng));
  }
  EXPECT_NEAR(sum / n * volume, 1.0, 0.03);
}

TEST(KernelDensity, InvariantUnderRotatingDataAndQuery) {
  Rng rng(3);
  const Pose X = make_pose(0.2, -0.4, 0.1, 0.3, -0.5, 0.7, 0.2);
  const Eigen::Quaterniond qX(X.rotation());
  KernelDensity a(2), b(2);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(rng.normal(0, 0.05), rng.normal(0, 0.05), rng.normal(0, 0.05));
    const Eigen::Quaterniond q = random_unit_quaternion(rng);
    const float r[2] = {static_cast<float>(rng.normal()), static_cast<float>(rng.normal())};
    const double w = rng.uniform() + 0.1;
    a.add(p, q, r, w);
    b.add(X * p, qX * q, r, w);
  }
  const KernelBandwidth bw{0.01, 20.0, 0.5};
  a.finalize(bw);
  b.finalize(bw);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    float r[2];
    a.sample(rng, &p, &q, r);
    const double la = a.log_pdf(p, q, r), lb = b.log_pdf(X * p, qX * q, r);
    EXPECT_NEAR(la, lb, 1e-9 * std::max(1.0, std::abs(la)));
    EXPECT_NEAR(a.log_pdf_pose(p, q), b.log_pdf_pose(X * p, qX * q), 1e-9 * std::max(1.0, std::abs(la)));
  }
}

TEST(KernelDensity, SamplesFollowTheKernels) {
  Rng rng(4);
  KernelDensity d(1);
  const Eigen::Quaterniond qa = random_unit_quaternion(rng), qb = random_unit_quaternion(rng);
  const float ra = 1.0f, rb = -3.0f;
  d.add(Eigen::Vector3d(0, 0, 0), qa, &ra, 1.0);
  d.add(Eigen::Vector3d(1, 0, 0), qb, &rb, 3.0);
  const KernelBandwidth bw{0.02, 200.0, 0.1};
  d.finalize(bw);
  const int n = 100000;
  int near_b = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double sum2 = 0, dot_sum = 0, r_sum = 0, r2 = 0;
  int na = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    float r;
    d.sample(rng, &p, &q, &r);
    if (p.x() > 0.5) {
      ++near_b;
      continue;
    }
    ++na;
    sum += p;
    sum2 += p.squaredNorm();
    dot_sum += std::abs(q.dot(qa));
    r_sum += r;
    r2 += (r - ra) * (r - ra);
  }
  EXPECT_NEAR(near_b, 0.75 * n, 5 * std::sqrt(n * 0.75 * 0.25));  // weights 1 : 3
  EXPECT_LT((sum / na).norm(), 5 * 0.02 / std::sqrt(na) * std::sqrt(3.0));
  EXPECT_NEAR(sum2 / na, 3 * 0.02 * 0.02, 0.03 * 3 * 0.02 * 0.02);
  EXPECT_NEAR(dot_sum / na, vmf_mean_resultant_length(200.0), 1e-3);
  EXPECT_NEAR(r_sum / na, ra, 0.005);
  EXPECT_NEAR(r2 / na, 0.01, 0.0005);
  // Same seed, same samples.
  Rng s1(9), s2(9);
  Eigen::Vector3d p1, p2;
  Eigen::Quaterniond q1, q2;
  d.sample(s1, &p1, &q1, nullptr);
  d.sample(s2, &p2, &q2, nullptr);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(q1.coeffs(), q2.coeffs());
}

// The guide table only starts the search: every draw is the kernel a binary
// search over the prefix sums of the weights picks for the same uniform.
TEST(KernelDensity, KernelDrawsAreTheFirstPrefixSumAboveTheUniform) {
  Rng build(21);
  for (const int n : {1, 2, 7, 500}) {
    KernelDensity d(0);
    for (int i = 0; i < n; ++i)
      d.add(Eigen::Vector3d(build.normal(), build.normal(), build.normal()), Eigen::Quaterniond::Identity(), nullptr,
            i % 5 == 0 ? 1e-6 : std::exp(4.0 * build.normal()));  // very uneven weights
    d.finalize(KernelBandwidth{});
    std::vector<double> cum(d.size());
    double acc = 0;
    for (std::size_t i = 0; i < d.size(); ++i) cum[i] = (acc += d.weight(i));
    Rng a(5), b(5);
    for (int k = 0; k < 20000; ++k) {
      const double u = b.uniform() * cum.back();
      const std::size_t want = std::min<std::size_t>(std::upper_bound(cum.begin(), cum.end(), u) - cum.begin(), d.size() - 1);
      ASSERT_EQ(d.sample_kernel(a), want) << n << " " << k;
    }
  }
}

TEST(KernelDensity, DescriptorMarginalAndConditional) {
  // Two kernels far apart in position with descriptors 0 and 10 (Eqs. 6-7).
  Rng rng(5);
  KernelDensity d(1);
  const float r0 = 0.0f, r10 = 10.0f;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  d.add(Eigen::Vector3d(0, 0, 0), q, &r0, 1.0);
  d.add(Eigen::Vector3d(1, 0, 0), q, &r10, 1.0);
  const double sr = 2.0;
  DensityCutoffs cut;
  cut.descriptor_sigmas = 10;  // (1 + 10) sigma_r = 22: both kernels count for r in [-2, 8]
  d.finalize(KernelBandwidth{0.01, 50.0, sr}, cut);
  auto normal = [&](double x, double m) {
    return std::exp(-(x - m) * (x - m) / (2 * sr * sr)) / std::sqrt(2 * kPi * sr * sr);
  };
  for (float r : {0.0f, 2.5f, 5.0f, 8.0f}) {
    EXPECT_NEAR(d.pdf_descriptor(&r), 0.5 * normal(r, 0) + 0.5 * normal(r, 10), 1e-12);  // Eq. 6
    const Eigen::Vector3d p(0.001, 0, 0);
    EXPECT_NEAR(d.conditional_pdf(p, q, &r), d.pdf(p, q, &r) / d.pdf_descriptor(&r), 1e-9 * d.pdf(p, q, &r) / d.pdf_descriptor(&r));  // Eq. 7
  }
  // The marginal integrates to one along r.
  double integral = 0;
  for (double r = -20; r < 30; r += 0.01) {
    const float rf = static_cast<float>(r);
    integral += d.pdf_descriptor(&rf) * 0.01;
  }
  EXPECT_NEAR(integral, 1.0, 1e-3);
  // Conditional sampling picks the kernel whose descriptor matches.
  const float r1 = -2.0f, r5 = 5.0f;
  int near_second = 0;
  const int n = 20000;
  ConditionalSampler at5(d, &r5);
  ASSERT_TRUE(at5.valid());
  EXPECT_NEAR(at5.descriptor_pdf(), d.pdf_descriptor(&r5), 1e-12);
  int near_second_sampler = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond qs;
    ASSERT_TRUE(d.sample_given_descriptor(&r1, rng, &p, &qs));
    ASSERT_LT(p.x(), 0.5);  // weight ratio e^{-(144 - 4) / 8}: never the far kernel
    ASSERT_TRUE(d.sample_given_descriptor(&r5, rng, &p, &qs));
    near_second += p.x() > 0.5;
    at5.sample(rng, &p, &qs);
    near_second_sampler += p.x() > 0.5;
  }
  EXPECT_NEAR(near_second, n / 2, 5 * std::sqrt(n / 4.0));  // r = 5 is halfway: 50 / 50
  EXPECT_NEAR(near_second_sampler, n / 2, 5 * std::sqrt(n / 4.0));
  // A descriptor beyond every cut-off: no sample, and the sampler says so.
  const float far = 40.0f;
  Eigen::Vector3d p;
  Eigen::Quaterniond qs;
  EXPECT_FALSE(d.sample_given_descriptor(&far, rng, &p, &qs));
  EXPECT_FALSE(ConditionalSampler(d, &far).valid());
  EXPECT_EQ(d.conditional_pdf(p, q, &far), 0.0);
}

TEST(KernelDensity, KernelsReadBackAndMisuseIsRefused) {
  KernelDensity d(2);
  const float r[2] = {1, 2};
  EXPECT_THROW_MESSAGE(d.finalize(KernelBandwidth{}), std::invalid_argument, "no kernel of positive weight");
  EXPECT_THROW_MESSAGE(d.add(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Quaterniond::Identity(), r), std::invalid_argument,
                       "non-finite position");
  EXPECT_THROW_MESSAGE(d.add(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), r, -1), std::invalid_argument,
                       "weight must be finite");
  d.add(Eigen::Vector3d(0.1, 0, 0), Eigen::Quaterniond(2, 0, 0, 0), r, 2.0);
  d.add(Eigen::Vector3d(0.2, 0, 0), Eigen::Quaterniond::Identity(), r, 0.0);  // dropped
  EXPECT_THROW_MESSAGE(d.pdf(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), r), std::logic_error, "before finalize");
  EXPECT_THROW_MESSAGE(d.finalize(KernelBandwidth{0, 1, 1}), std::invalid_argument, "bandwidths must be positive");
  d.finalize(KernelBandwidth{});
  ASSERT_EQ(d.size(), 1u);
  const Kernel k = d.kernel(0);
  EXPECT_EQ(k.p, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NEAR(k.q.w(), 1.0, 1e-15);  // normalised
  EXPECT_EQ(k.r[1], 2.0f);
  EXPECT_EQ(k.weight, 1.0);
  EXPECT_EQ(d.source_index(0), 0u);
  Kernel bad;
  bad.r = Eigen::VectorXf::Zero(3);
  EXPECT_THROW_MESSAGE(d.add(bad), std::invalid_argument, "descriptor size 3, expected 2");
}
