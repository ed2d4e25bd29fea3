// Statistics for the study report of `gengrasp experiment`: paired comparison
// of two variants on the same test cases (exact McNemar test) and confidence
// intervals of success rates (Wilson score interval).
#pragma once

#include <vector>

namespace gengrasp {

// Two-tailed exact McNemar test of two variants run on the same test cases.
//   b  cases only variant A succeeded on (>= 0)
//   c  cases only variant B succeeded on (>= 0)
// Under the null hypothesis each discordant case is A's with probability 1/2,
// so this is the two-tailed binomial test of min(b, c) in Binomial(b + c, 1/2):
//   p = min(1, 2 * sum_{i <= min(b,c)} C(b+c, i) / 2^(b+c)),   p = 1 when b + c == 0.
// Computed with lgamma and log-sum-exp: accurate for b + c up to many thousands.
// Throws std::invalid_argument when b or c is negative.
double mcnemar_exact_p(int b, int c);

// The 2x2 table of paired outcomes of variants A and B on the same cases.
struct PairedCounts {
  int both = 0;     // a[i] && b[i]
  int only_a = 0;   // a[i] && !b[i]   (McNemar's b)
  int only_b = 0;   // !a[i] && b[i]   (McNemar's c)
  int neither = 0;  // !a[i] && !b[i]
};

// Counts the paired outcomes; a[i], b[i] are the successes of A and B on case i.
// Throws std::invalid_argument when the sizes differ.
PairedCounts paired_counts(const std::vector<bool>& a, const std::vector<bool>& b);

// A success rate with its confidence interval [lo, hi] (both in [0, 1]).
struct Proportion {
  int successes = 0;
  int trials = 0;
  double rate = 0.0;  // successes / trials, 0 when trials == 0
  double lo = 0.0;
  double hi = 1.0;
};

// Wilson score interval of `successes` out of `trials` at normal quantile z
// (1.96: 95 %). reference: Wilson 1927; with n trials, p = k / n:
//   centre = (p + z^2/2n) / (1 + z^2/n),
//   half   = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
// trials == 0 gives rate 0 and the uninformative interval [0, 1].
// Throws std::invalid_argument unless 0 <= successes <= trials and z > 0.
Proportion wilson_interval(int successes, int trials, double z = 1.96);

}  // namespace gengrasp
