#include "core/learning/hand_config_model.h"

#include <algorithm>
#include <cassert>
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
  assert(h_grasp.size() == h_approach.size());
  assert(params.num_kernels >= 2 && params.sigma > 0 && params.beta > 0);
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

double HandConfigModel::log_density(const Eigen::VectorXd& h) const {
  assert(h.size() == h_grasp_.size());
  const double s2 = params_.sigma * params_.sigma;
  const double log_norm = -0.5 * dim() * std::log(2.0 * M_PI * s2);
  const Eigen::VectorXd d = h - h_grasp_;
  if (length_ < 1e-12) return log_norm - 0.5 * d.squaredNorm() / s2;
  // Split d into its component along the line (t, in joint units) and across it.
  const double t = d.dot(direction_) / length_;
  const double across2 = std::max(0.0, d.squaredNorm() - t * t);
  const double step = length_ * 2.0 * params_.beta / (params_.num_kernels - 1);
  // Kernel j sits at t_j = gamma_j * length along the line; weight times
  // Gaussian is itself Gaussian in t_j, log = -alpha t_j^2 - (t - t_j)^2 / (2 s2),
  // centred at t / (1 + 2 alpha s2) with standard deviation sigma / sqrt(1 + 2 alpha s2).
  const double shrink = 1.0 + 2.0 * params_.alpha * s2;
  const double centre = t / shrink;
  const double reach = params_.cutoff_sigmas * params_.sigma / std::sqrt(shrink);
  const double t0 = -params_.beta * length_;
  int lo = static_cast<int>(std::floor((centre - reach - t0) / step));
  int hi = static_cast<int>(std::ceil((centre + reach - t0) / step));
  // Beyond either end of the line the terms fall off from the end kernel
  // inwards, so keep a window's width of kernels there.
  const int width = std::max(1, hi - lo);
  lo = std::clamp(lo, 0, params_.num_kernels - 1);
  hi = std::clamp(hi, 0, params_.num_kernels - 1);
  if (hi - lo < width) {
    if (lo == 0) hi = std::min(params_.num_kernels - 1, width);
    if (hi == params_.num_kernels - 1) lo = std::max(0, hi - width);
  }
  double acc = -INFINITY;
  for (int j = lo; j <= hi; ++j) {
    const double dt = t - (t0 + step * j);
    acc = log_sum_exp_add(acc, std::log(weights_[static_cast<size_t>(j)]) - 0.5 * dt * dt / s2);
  }
  if (acc == -INFINITY) {
    // Far from every kernel: use the nearest one so the value stays finite and ordered.
    const int j = std::clamp(static_cast<int>(std::lround((t - t0) / step)), 0, params_.num_kernels - 1);
    const double dt = t - (t0 + step * j);
    acc = std::log(std::max(weights_[static_cast<size_t>(j)], 1e-300)) - 0.5 * dt * dt / s2;
  }
  return log_norm - 0.5 * across2 / s2 + acc;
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
