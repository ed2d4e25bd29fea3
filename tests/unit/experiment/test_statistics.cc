// core/experiment/statistics: exact McNemar test, paired counts, Wilson interval.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "../expect_error.h"
#include "core/experiment/statistics.h"

using namespace gengrasp;

namespace {


// Two-tailed exact p by exact integer binomial coefficients (n <= 60).
long double exact_p_by_integers(int b, int c) {
  const int n = b + c;
  const int k = std::min(b, c);
  std::uint64_t coeff = 1;  // C(n, i)
  std::uint64_t sum = 0;
  for (int i = 0; i <= k; ++i) {
    sum += coeff;
    coeff = coeff * static_cast<std::uint64_t>(n - i) / static_cast<std::uint64_t>(i + 1);
  }
  return std::min(1.0L, 2.0L * static_cast<long double>(sum) / std::ldexp(1.0L, n));
}

// The same by the recurrence of the terms in long double (any n up to ~16000).
long double exact_p_by_recurrence(int b, int c) {
  const int n = b + c;
  const int k = std::min(b, c);
  long double term = std::ldexp(1.0L, -n);  // C(n,0) 2^-n
  long double sum = 0.0L;
  for (int i = 0; i <= k; ++i) {
    sum += term;
    term = term * (n - i) / (i + 1);
  }
  return std::min(1.0L, 2.0L * sum);
}

}  // namespace

TEST(McNemar, KnownSmallValues) {
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 0.021484375, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(2, 8), 0.109375, 1e-12);  // 2 * 56 / 1024
}

TEST(McNemar, NoDiscordantPairsGivesOne) { EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0); }

TEST(McNemar, EqualCountsGiveOne) {
  for (int b : {1, 2, 5, 17, 100, 2500}) EXPECT_EQ(mcnemar_exact_p(b, b), 1.0) << b;
}

TEST(McNemar, IsSymmetricInTheTwoCounts) {
  for (int b = 0; b < 25; ++b)
    for (int c = 0; c < 25; ++c) EXPECT_EQ(mcnemar_exact_p(b, c), mcnemar_exact_p(c, b));
}

TEST(McNemar, MatchesAnExactIntegerSum) {
  const long double expected = exact_p_by_integers(10, 30);
  EXPECT_NEAR(mcnemar_exact_p(10, 30) / static_cast<double>(expected), 1.0, 1e-10);
  for (int b = 0; b <= 30; ++b)
    for (int c : {0, 1, 7, 30}) {
      const double want = static_cast<double>(exact_p_by_integers(b, c));
      EXPECT_NEAR(mcnemar_exact_p(b, c), want, 1e-12 + 1e-10 * want) << b << " " << c;
    }
}

TEST(McNemar, StaysAccurateForThousandsOfPairs) {
  for (auto [b, c] : {std::pair{1400, 1600}, std::pair{900, 1100}, std::pair{100, 3000},
                      std::pair{1990, 2010}}) {
    const double want = static_cast<double>(exact_p_by_recurrence(b, c));
    const double got = mcnemar_exact_p(b, c);
    ASSERT_TRUE(std::isfinite(got));
    EXPECT_GE(got, 0.0);
    EXPECT_LE(got, 1.0);
    if (want > 1e-300) {
      EXPECT_NEAR(got / want, 1.0, 1e-8) << b << " " << c << " " << want;
    }
  }
  // Far apart: tiny but not NaN.
  EXPECT_GE(mcnemar_exact_p(0, 3000), 0.0);
  EXPECT_LT(mcnemar_exact_p(100, 3000), 1e-100);
}

TEST(McNemar, RejectsNegativeCounts) {
  EXPECT_THROW_MESSAGE(mcnemar_exact_p(-1, 3), std::invalid_argument, "negative count");
  EXPECT_THROW_MESSAGE(mcnemar_exact_p(3, -1), std::invalid_argument, "negative count");
}

TEST(PairedCounts, CountsEachCellOfTheTable) {
  const std::vector<bool> a = {true, true, false, false, true, false, true};
  const std::vector<bool> b = {true, false, true, false, true, false, false};
  const PairedCounts n = paired_counts(a, b);
  EXPECT_EQ(n.both, 2);
  EXPECT_EQ(n.only_a, 2);
  EXPECT_EQ(n.only_b, 1);
  EXPECT_EQ(n.neither, 2);
}

TEST(PairedCounts, EmptyListsGiveZeros) {
  const PairedCounts n = paired_counts({}, {});
  EXPECT_EQ(n.both + n.only_a + n.only_b + n.neither, 0);
}

TEST(PairedCounts, SizeMismatchThrows) {
  EXPECT_THROW_MESSAGE(paired_counts({true, false}, {true}), std::invalid_argument, "differ in size (2 vs 1)");
}

TEST(Wilson, KnownValues) {
  const Proportion p = wilson_interval(8, 10);
  EXPECT_EQ(p.successes, 8);
  EXPECT_EQ(p.trials, 10);
  EXPECT_DOUBLE_EQ(p.rate, 0.8);
  EXPECT_NEAR(p.lo, 0.490, 1e-3);
  EXPECT_NEAR(p.hi, 0.943, 1e-3);

  const Proportion zero = wilson_interval(0, 10);
  EXPECT_EQ(zero.lo, 0.0);
  EXPECT_NEAR(zero.hi, 0.2775, 1e-3);
  const Proportion all = wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-3);
  EXPECT_EQ(all.hi, 1.0);

  const Proportion half = wilson_interval(50, 100);
  EXPECT_NEAR(half.lo, 0.4038, 1e-3);
  EXPECT_NEAR(half.hi, 0.5962, 1e-3);
}

TEST(Wilson, WiderAtHigherConfidence) {
  const Proportion p95 = wilson_interval(30, 60);
  const Proportion p99 = wilson_interval(30, 60, 2.576);
  EXPECT_LT(p99.lo, p95.lo);
  EXPECT_GT(p99.hi, p95.hi);
}

TEST(Wilson, NoTrialsIsUninformative) {
  const Proportion p = wilson_interval(0, 0);
  EXPECT_EQ(p.rate, 0.0);
  EXPECT_EQ(p.lo, 0.0);
  EXPECT_EQ(p.hi, 1.0);
}

TEST(Wilson, RejectsImpossibleCounts) {
  EXPECT_THROW_MESSAGE(wilson_interval(11, 10), std::invalid_argument, "0 <= successes <= trials");
  EXPECT_THROW_MESSAGE(wilson_interval(-1, 10), std::invalid_argument, "0 <= successes <= trials");
  EXPECT_THROW_MESSAGE(wilson_interval(1, 10, 0.0), std::invalid_argument, "z must be positive");
}
