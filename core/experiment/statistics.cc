#include "core/experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gengrasp {

namespace {

// log C(n, k)
double log_binomial(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

double mcnemar_exact_p(int b, int c) {
  if (b < 0 || c < 0)
    throw std::invalid_argument("mcnemar_exact_p: negative count (b=" + std::to_string(b) +
                                ", c=" + std::to_string(c) + ")");
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // log of the lower tail sum_{i<=k} C(n,i) 2^-n, by log-sum-exp; the largest
  // term of a lower tail with k <= n/2 is the last one (i = k).
  const double log_max = log_binomial(n, k);
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) sum += std::exp(log_binomial(n, i) - log_max);
  const double log_tail = log_max + std::log(sum) - n * std::log(2.0);
  return std::min(1.0, 2.0 * std::exp(log_tail));
}

PairedCounts paired_counts(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired_counts: outcome lists differ in size (" +
                                std::to_string(a.size()) + " vs " + std::to_string(b.size()) + ")");
  PairedCounts counts;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] && b[i]) ++counts.both;
    else if (a[i]) ++counts.only_a;
    else if (b[i]) ++counts.only_b;
    else ++counts.neither;
  }
  return counts;
}

Proportion wilson_interval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilson_interval: need 0 <= successes <= trials (got " +
                                std::to_string(successes) + " of " + std::to_string(trials) + ")");
  if (!(z > 0.0) || !std::isfinite(z))
    throw std::invalid_argument("wilson_interval: z must be positive and finite");
  Proportion out;
  out.successes = successes;
  out.trials = trials;
  if (trials == 0) return out;
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  out.rate = p;
  out.lo = std::max(0.0, centre - half);
  out.hi = std::min(1.0, centre + half);
  // Exact at the ends (rounding could leave 1e-17 away from them).
  if (successes == 0) out.lo = 0.0;
  if (successes == trials) out.hi = 1.0;
  return out;
}

}  // namespace gengrasp
