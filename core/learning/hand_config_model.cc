#include "core/learning/hand_config_model.h"

#include "core/common/check.h"

#include <algorithm>
#include <cmath>

#include "core/common/random.h"

namespace gengrasp {

namespace {
double log_sum_exp_add(double acc, double x) {
  if (acc == -INFINITY) return x;
  if (x > acc) std::swap(acc, x);
  return acc + std::log1p(std::exp(x - acc));
}
}  // namespace

HandConfigModel::HandConfigModel(const Eigen::VectorXd& h_grasp, const Eigen::VectorXd& h_approach,
                                 const HandConfigParams& params)
    : params_(params), h_grasp_(h_grasp), h_approach_(h_approach) {
  GENGRASP_CHECK_ARGUMENT_SIZE(h_approach.size(), h_grasp.size(), "the approach configuration");
  GENGRASP_CHECK(params.num_kernels >= 2 && params.sigma > 0 && params.beta > 0, "hand-configuration parameters");
  direction_ = h_approach_ - h_grasp_;
  length_ = direction_.norm();
  weights_.resize(static_cast<size_t>(params.num_kernels));
  double total = 0.0;
  for (int j = 0; j < params.num_kernels; ++j) {
    const double g = kernel_gamma(j);
    // ||h_c(gamma) - h^g||^2 = gamma^2 ||h^t - h^g||^2
    weights_[static_cast<size_t>(j)] = std::exp(-params.alpha * g * g * length_ * length_);
    total += weights_[static_cast<size_t>(j)];
  }
  log_total_ = std::log(total);
  cumulative_.resize(weights_.size());
  double running = 0.0;
  for (size_t j = 0; j < weights_.size(); ++j) {
    weights_[j] /= total;
    running += weights_[j];
    cumulative_[j] = running;
  }
}

Eigen::VectorXd HandConfigModel::config_at(double gamma) const {
  return (1.0 - gamma) * h_grasp_ + gamma * h_approach_;
}

double HandConfigModel::kernel_gamma(int j) const {
  return -params_.beta + 2.0 * params_.beta * j / (params_.num_kernels - 1);
}

namespace {

// sum_{m=1..n} T_m with T_m = r^m q^{m(m-1)/2}, for 0 <= r <= 1 and 0 < q <= 1:
// the terms of a Gaussian over kernel indices, seen from its peak (T_0 = 1),
// by four interleaved multiplicative recurrences (no exp per term). Stops once
// the terms fall below 1e-18 of the peak: they only fall further.
double gaussian_side_sum(double r, double q, int n) {
  if (n <= 0 || r <= 0) return 0.0;
  // Lane k holds T_{m+k}; T_{m+4} = T_m r^4 q^{4m+6}, and that factor gains q^16 a step.
  const double q2 = q * q, q4 = q2 * q2, r4 = (r * r) * (r * r);
  double T[4], R[4];
  T[0] = r;
  T[1] = T[0] * r * q;
  T[2] = T[1] * r * q2;
  T[3] = T[2] * r * q2 * q;
  R[0] = r4 * q4 * q4 * q2;  // m = 1: r^4 q^10
  for (int k = 1; k < 4; ++k) R[k] = R[k - 1] * q4;
  const double Q = (q4 * q4) * (q4 * q4);
  double s[4] = {0, 0, 0, 0};
  int m = 1;
  for (; m + 3 <= n; m += 4) {
    for (int k = 0; k < 4; ++k) s[k] += T[k];
    if (T[3] < 1e-18) return (s[0] + s[1]) + (s[2] + s[3]);
    for (int k = 0; k < 4; ++k) T[k] *= R[k], R[k] *= Q;
  }
  for (int k = 0; m + k <= n; ++k) s[k] += T[k];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// erfc(x) e^{x^2} for x >= 0 (the asymptotic series beyond 26, relative error < 1e-14).
double erfcx(double x) {
  if (x < 26.0) return std::exp(x * x) * std::erfc(x);
  const double r = 1.0 / (x * x);
  return (1.0 / (x * 1.7724538509055160273)) *
         (1.0 + r * (-0.5 + r * (0.75 + r * (-1.875 + r * (6.5625 + r * -36.09375)))));
}

// sum_{j=0}^{N-1} exp(-a ((j - v)^2 - (j0 - v)^2)): a Gaussian over kernel
// indices, relative to its term at j0, by the Euler-Maclaurin formula (the
// integral over [0, N-1], half the end terms, and the end corrections up to
// the fifth derivative). Valid when the Gaussian is wide in indices
// (1 / sqrt(2a) >= 16) and decays slowly at an end it lies beyond
// (2a (0 - v), 2a (v - N + 1) <= 0.1): the error is then below ~1e-13 relative.
double gaussian_sum_euler_maclaurin(double a, double v, int N, int j0) {
  constexpr double kSqrtPi = 1.7724538509055160273;
  const double R = N - 1, sa = std::sqrt(a), y0 = j0 - v;
  const double u0 = sa * (0.0 - v), u1 = sa * (R - v);
  double I;  // the integral over [0, R], relative to the term at j0
  if (u0 >= 0)  // v at or before the first kernel (j0 = 0)
    I = erfcx(u0) - std::exp(u0 * u0 - u1 * u1) * erfcx(u1);
  else if (u1 <= 0)  // v at or past the last kernel (j0 = N - 1)
    I = erfcx(-u1) - std::exp(u1 * u1 - u0 * u0) * erfcx(-u0);
  else
    I = std::exp(a * y0 * y0) * (std::erf(u1) - std::erf(u0));
  I *= kSqrtPi / (2.0 * sa);
  // At an end x (y = x - v): f(x) = exp(-a y^2) and its first, third and fifth
  // derivatives, relative to f(j0).
  auto end = [&](double y, double* f, double* d1, double* d3, double* d5) {
    *f = std::exp(-a * (y * y - y0 * y0));
    const double ay = a * y, a2 = a * a;
    *d1 = -2.0 * ay * *f;
    *d3 = (12.0 * a * ay - 8.0 * a2 * ay * y * y) * *f;
    *d5 = (-32.0 * a2 * a2 * ay * y * y * y * y + 160.0 * a2 * a * ay * y * y - 120.0 * a2 * ay) * *f;
  };
  double fL, d1L, d3L, d5L, fR, d1R, d3R, d5R;
  end(0.0 - v, &fL, &d1L, &d3L, &d5L);
  end(R - v, &fR, &d1R, &d3R, &d5R);
  return I + 0.5 * (fL + fR) + (d1R - d1L) / 12.0 - (d3R - d3L) / 720.0 + (d5R - d5L) / 30240.0;
}

}  // namespace

// Eq. 26 (Kopicki 2019): log C^g(h) = log sum_j w_j N(h | h_c(gamma_j), sigma).
// Kernel j sits at t_j = t0 + step j along the line; with d = h - h^g split
// into t (along) and across, log(w_j N_j) = -alpha t_j^2 - log Z
// - (t - t_j)^2 / (2 s2) - across^2 / (2 s2) + log norm, a quadratic in j. The
// sum is taken from its largest term outwards, each term from the last by a
// product (gaussian_side_sum), or, when the Gaussian spans many kernels, by
// the Euler-Maclaurin formula (gaussian_sum_euler_maclaurin); both agree with
// the sum over every kernel to about 1e-13 relative. No allocation.
double HandConfigModel::log_density(const Eigen::VectorXd& h) const {
  GENGRASP_CHECK_ARGUMENT_SIZE(h.size(), h_grasp_.size(), "the configuration");
  const double s2 = params_.sigma * params_.sigma;
  const double log_norm = -0.5 * dim() * std::log(2.0 * M_PI * s2);
  double d2 = 0.0, t = 0.0;
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    const double di = h[i] - h_grasp_[i];
    d2 += di * di;
    t += di * direction_[i];
  }
  if (length_ < 1e-12) return log_norm - 0.5 * d2 / s2;
  t /= length_;
  const double across2 = std::max(0.0, d2 - t * t);
  const int N = params_.num_kernels;
  const double step = length_ * 2.0 * params_.beta / (N - 1);
  const double t0 = -params_.beta * length_;
  const double alpha = params_.alpha;
  // e(t_j) = -alpha t_j^2 - (t - t_j)^2 / (2 s2), largest at t / (1 + 2 alpha s2).
  auto e = [&](double tj) { return -alpha * tj * tj - 0.5 * (t - tj) * (t - tj) / s2; };
  const double a = alpha + 0.5 / s2;  // e(t_j) = -a t_j^2 + (t / s2) t_j - t^2 / (2 s2)
  const double centre = t / (1.0 + 2.0 * alpha * s2);
  const int j0 = static_cast<int>(std::clamp(std::round((centre - t0) / step), 0.0, static_cast<double>(N - 1)));
  const double tj0 = t0 + step * j0;
  const double rest = log_norm - 0.5 * across2 / s2 + e(tj0) - log_total_;
  // In kernel indices the terms are exp(-a_j (j - v)^2) times a constant.
  const double a_j = a * step * step, v = (centre - t0) / step;
  const double beyond = std::max({0.0, -v, v - (N - 1)});
  if (a_j <= 1.0 / 512 && 2.0 * a_j * beyond <= 0.1)
    return rest + std::log(gaussian_sum_euler_maclaurin(a_j, v, N, j0));
  // Ratios of neighbouring terms: exp(e(t_{j+1}) - e(t_j)) going up, the
  // reverse going down; each next ratio is the last times exp(-2 a step^2).
  const double q = std::exp(-2.0 * a * step * step);
  const double up = std::exp(-a * step * (2.0 * tj0 + step) + t * step / s2);
  const double down = std::exp(a * step * (2.0 * tj0 - step) - t * step / s2);
  const double sum = 1.0 + gaussian_side_sum(std::min(up, 1.0), q, N - 1 - j0) +
                     gaussian_side_sum(std::min(down, 1.0), q, j0);
  return rest + std::log(sum);
}

double HandConfigModel::log_density_brute_force(const Eigen::VectorXd& h) const {
  const double s2 = params_.sigma * params_.sigma;
  const double log_norm = -0.5 * dim() * std::log(2.0 * M_PI * s2);
  double acc = -INFINITY;
  for (int j = 0; j < params_.num_kernels; ++j) {
    const double r2 = (h - config_at(kernel_gamma(j))).squaredNorm();
    acc = log_sum_exp_add(acc, std::log(weights_[static_cast<size_t>(j)]) - 0.5 * r2 / s2);
  }
  return log_norm + acc;
}

Eigen::VectorXd HandConfigModel::sample(Rng& rng, const Eigen::VectorXd* lower,
                                        const Eigen::VectorXd* upper) const {
  const double u = rng.uniform();
  const auto it = std::lower_bound(cumulative_.begin(), cumulative_.end(), u);
  const int j = static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative_.begin(),
                                                          params_.num_kernels - 1));
  Eigen::VectorXd h = config_at(kernel_gamma(j));
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    h[i] += params_.sigma * rng.normal();
    if (lower) h[i] = std::max(h[i], (*lower)[i]);
    if (upper) h[i] = std::min(h[i], (*upper)[i]);
  }
  return h;
}

}  // namespace gengrasp
