#include "core/density/vmf.h"

#include <cmath>
#include <limits>

namespace gengrasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// log I_nu(x) - x by the power series sum_m (x/2)^(2m+nu) / (m! (m+nu)!),
// all terms positive; used for x < 30 where the sum stays far from overflow.
double log_series_scaled(int nu, double x) {
  const double h = 0.5 * x;
  double term = 1.0;
  for (int j = 1; j <= nu; ++j) term *= h / j;  // (x/2)^nu / nu!
  if (term == 0.0) {                            // underflow for tiny x: use logs
    double log_term = nu * std::log(h);
    for (int j = 2; j <= nu; ++j) log_term -= std::log(static_cast<double>(j));
    return log_term - x;  // higher terms are negligible here
  }
  double sum = term;
  const double h2 = h * h;
  for (int m = 1; m < 500; ++m) {
    term *= h2 / (static_cast<double>(m) * (m + nu));
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return std::log(sum) - x;
}

// log(e^-x I_nu(x)) by the large-argument expansion
// e^-x I_nu(x) ~ (2 pi x)^-1/2 sum_m (-1)^m a_m / x^m, a_m = prod_{j<=m} (4nu^2 - (2j-1)^2) / (m! 8^m).
double log_asymptotic_scaled(int nu, double x) {
  const double mu = 4.0 * nu * nu;
  double term = 1.0, sum = 1.0;
  for (int m = 1; m < 60; ++m) {
    const double next = term * -(mu - (2.0 * m - 1) * (2.0 * m - 1)) / (8.0 * m * x);
    if (std::abs(next) >= std::abs(term)) break;  // the series is asymptotic: stop at its smallest term
    term = next;
    sum += term;
    if (std::abs(term) < 1e-17 * std::abs(sum)) break;
  }
  return std::log(sum) - 0.5 * std::log(2.0 * kPi * x);
}

// Gamma(3/2) sample: Exp(1) + N(0,1)^2 / 2 (a sum of Gamma(1) and Gamma(1/2)).
double gamma_three_halves(Rng& rng) {
  const double z = rng.normal();
  return -std::log1p(-rng.uniform()) + 0.5 * z * z;
}

}  // namespace

double log_bessel_i_scaled(int nu, double x) {
  if (!(x >= 0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0) return nu == 0 ? 0.0 : -std::numeric_limits<double>::infinity();
  return x < 30.0 ? log_series_scaled(nu, x) : log_asymptotic_scaled(nu, x);
}

double vmf_log_normaliser(double kappa) {
  if (kappa <= 0) return -std::log(2.0 * kPi * kPi);  // uniform on S^3
  // log k - log(4 pi^2) - log I_1(k), with log I_1(k) = k + log(e^-k I_1(k)).
  return std::log(kappa) - std::log(4.0 * kPi * kPi) - (kappa + log_bessel_i_scaled(1, kappa));
}

double vmf_mean_resultant_length(double kappa) {
  if (kappa <= 0) return 0.0;
  return std::exp(log_bessel_i_scaled(2, kappa) - log_bessel_i_scaled(1, kappa));
}

double vmf_kappa_for_rotation_stddev(double sigma) { return 4.0 / (sigma * sigma); }

double vmf_log_pdf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& mu, double kappa) {
  return vmf_log_normaliser(kappa) + kappa * mu.dot(q);
}

double antipodal_vmf_log_pdf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& mu,
                             double kappa) {
  // log((e^{kt} + e^{-kt}) / 2) = k|t| + log((1 + e^{-2k|t|}) / 2), stable for any k.
  const double t = std::abs(mu.dot(q));
  return vmf_log_normaliser(kappa) + kappa * t + std::log1p(std::exp(-2.0 * kappa * t)) -
         std::log(2.0);
}

Eigen::Quaterniond random_unit_quaternion(Rng& rng) {
  while (true) {
    Eigen::Vector4d g(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    const double n = g.norm();
    if (n > 1e-12) {
      g /= n;
      return Eigen::Quaterniond(g[0], g[1], g[2], g[3]);
    }
  }
}

Eigen::Quaterniond sample_vmf(const Eigen::Quaterniond& mu_in, double kappa, Rng& rng) {
  const Eigen::Quaterniond mu = mu_in.normalized();
  if (!(kappa > 0)) return random_unit_quaternion(rng);
  // Wood (1994) for S^{m-1}, m = 4: sample w = mu . q, then a uniform direction.
  constexpr double m1 = 3.0;  // m - 1
  const double b = m1 / (2.0 * kappa + std::sqrt(4.0 * kappa * kappa + m1 * m1));
  const double x0 = (1.0 - b) / (1.0 + b);
  // log(1 - x0^2) with 1 - x0 = 2b / (1 + b) and 1 + x0 = 2 / (1 + b), no cancellation.
  const double log_1mx0sq = std::log(4.0 * b) - 2.0 * std::log1p(b);
  const double c = kappa * x0 + m1 * log_1mx0sq;
  double w = 1.0;
  for (int attempt = 0; attempt < 100000; ++attempt) {
    const double ga = gamma_three_halves(rng), gb = gamma_three_halves(rng);
    const double z = ga / (ga + gb);  // Beta(3/2, 3/2)
    const double denom = 1.0 - (1.0 - b) * z;
    w = (1.0 - (1.0 + b) * z) / denom;
    // 1 - x0 w = (1 - w) + w (1 - x0), with 1 - w = 2 b z / denom.
    const double one_minus_x0w = 2.0 * b * z / denom + w * (2.0 * b / (1.0 + b));
    const double u = rng.uniform();
    if (kappa * w + m1 * std::log(one_minus_x0w) - c >= std::log(1.0 - u)) break;
  }
  // A uniform unit vector orthogonal to mu in R^4.
  const Eigen::Vector4d m(mu.w(), mu.x(), mu.y(), mu.z());
  Eigen::Vector4d v;
  do {
    v = Eigen::Vector4d(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    v -= v.dot(m) * m;
  } while (v.norm() < 1e-9);
  v.normalize();
  const Eigen::Vector4d x = w * m + std::sqrt(std::max(0.0, 1.0 - w * w)) * v;
  return Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
}

Eigen::Quaterniond sample_antipodal_vmf(const Eigen::Quaterniond& mu, double kappa, Rng& rng) {
  Eigen::Quaterniond q = sample_vmf(mu, kappa, rng);
  if (rng.uniform() < 0.5) q.coeffs() *= -1.0;
  return q;
}

}  // namespace gengrasp
