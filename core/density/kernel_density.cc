#include "core/density/kernel_density.h"

#include "core/common/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/density/vmf.h"

namespace gengrasp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// The antipodal part of Theta relative to its one-sided peak:
// (e^{kt} + e^{-kt}) / (2 e^k) = e^{k(t-1)} (1 + e^{-2kt}) / 2, for t = |mu.q| >= 0.
inline double antipodal_factor(double kappa, double t) {
  const double x = 2.0 * kappa * t;
  return x < 40.0 ? 0.5 * (1.0 + std::exp(-x)) : 0.5;
}

template <class T>
void permute(std::vector<T>& v, const std::vector<int>& order) {
  std::vector<T> out;
  out.reserve(order.size());
  for (int i : order) out.push_back(v[static_cast<std::size_t>(i)]);
  v.swap(out);
}

}  // namespace

KernelDensity::KernelDensity(int descriptor_dim) : nr_(descriptor_dim) {
  if (descriptor_dim < 0) throw std::invalid_argument("KernelDensity: negative descriptor size");
}

void KernelDensity::reserve(std::size_t n) {
  positions_.reserve(n);
  orientations_.reserve(n);
  descriptors_.reserve(n * nr_);
  weights_.reserve(n);
}

void KernelDensity::add(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r,
                        double weight) {
  if (!p.allFinite() || !q.coeffs().allFinite() || q.norm() < 1e-9)
    throw std::invalid_argument("KernelDensity::add: non-finite position or zero quaternion");
  if (!(weight >= 0) || !std::isfinite(weight))
    throw std::invalid_argument("KernelDensity::add: weight must be finite and >= 0");
  positions_.push_back(p);
  orientations_.push_back(q.normalized());
  for (int k = 0; k < nr_; ++k) descriptors_.push_back(r[k]);
  weights_.push_back(weight);
  source_.push_back(added_++);
  finalized_ = false;
}

void KernelDensity::add(const Kernel& kernel) {
  if (kernel.r.size() != nr_)
    throw std::invalid_argument("KernelDensity::add: descriptor size " +
                                std::to_string(kernel.r.size()) + ", expected " +
                                std::to_string(nr_));
  add(kernel.p, kernel.q, kernel.r.data(), kernel.weight);
}

void KernelDensity::finalize(const KernelBandwidth& bw, const DensityCutoffs& cut) {
  if (!(bw.sigma_p > 0) || !(bw.kappa >= 0) || (nr_ > 0 && !(bw.sigma_r > 0)) ||
      !std::isfinite(bw.sigma_p) || !std::isfinite(bw.kappa))
    throw std::invalid_argument("KernelDensity: bandwidths must be positive and finite");
  if (!(cut.position_sigmas > 0) || !(cut.orientation_log > 0) || !(cut.descriptor_sigmas > 0))
    throw std::invalid_argument("KernelDensity: cut-offs must be positive");
  // Drop zero-weight kernels, normalise (Eq. 2: weights sum to 1).
  std::vector<int> keep;
  double total = 0;
  for (std::size_t i = 0; i < weights_.size(); ++i)
    if (weights_[i] > 0) keep.push_back(static_cast<int>(i)), total += weights_[i];
  if (keep.empty() || !(total > 0) || !std::isfinite(total))
    throw std::invalid_argument("KernelDensity: no kernel of positive weight");
  bw_ = bw;
  cut_ = cut;
  std::vector<float> d;
  d.reserve(keep.size() * nr_);
  for (int i : keep) d.insert(d.end(), descriptors_.begin() + i * nr_, descriptors_.begin() + (i + 1) * nr_);
  descriptors_.swap(d);
  permute(positions_, keep);
  permute(orientations_, keep);
  permute(weights_, keep);
  permute(source_, keep);
  for (double& w : weights_) w /= total;

  // Reorder kernels cell by cell so each grid range is a contiguous run of kernels.
  const double cell = cut.position_sigmas * bw.sigma_p;
  grid_.build(positions_, cell);
  const std::vector<int> order = grid_.order();
  d.clear();
  for (int i : order) d.insert(d.end(), descriptors_.begin() + i * nr_, descriptors_.begin() + (i + 1) * nr_);
  descriptors_.swap(d);
  permute(positions_, order);
  permute(orientations_, order);
  permute(weights_, order);
  permute(source_, order);
  grid_.build(positions_, cell);
  for (std::size_t k = 0; k < grid_.order().size(); ++k)
    GENGRASP_CHECK(grid_.order()[k] == static_cast<int>(k), "the kernels are not in the grid's cell order");

  cumulative_.resize(weights_.size());
  double acc = 0;
  for (std::size_t i = 0; i < weights_.size(); ++i) cumulative_[i] = (acc += weights_[i]);
  guide_.assign(weights_.size() + 1, 0);
  for (std::size_t b = 0, i = 0; b < guide_.size(); ++b) {
    const double lo = acc * static_cast<double>(b) / static_cast<double>(guide_.size());
    while (i < cumulative_.size() && cumulative_[i] <= lo) ++i;
    guide_[b] = static_cast<std::uint32_t>(i);
  }

  log_norm_p_ = -1.5 * std::log(2 * kPi * bw.sigma_p * bw.sigma_p);
  log_norm_q_peak_ = vmf_log_normaliser(bw.kappa) + bw.kappa;
  log_norm_r_ = nr_ > 0 ? -0.5 * nr_ * std::log(2 * kPi * bw.sigma_r * bw.sigma_r) : 0.0;
  inv_2sp2_ = 1.0 / (2 * bw.sigma_p * bw.sigma_p);
  inv_2sr2_ = nr_ > 0 ? 1.0 / (2 * bw.sigma_r * bw.sigma_r) : 0.0;
  cut_p2_ = cell * cell;
  cut_r2_ = std::pow((std::sqrt(static_cast<double>(nr_)) + cut.descriptor_sigmas) * bw.sigma_r, 2);
  cut_q_ = bw.kappa > 0 ? 1.0 - cut.orientation_log / bw.kappa : -1.0;  // minimum |q . q_j|
  finalized_ = true;
}

void KernelDensity::require_finalized() const {
  if (!finalized_) throw std::logic_error("KernelDensity used before finalize()");
}

Kernel KernelDensity::kernel(std::size_t i) const {
  Kernel k;
  k.p = positions_[i];
  k.q = orientations_[i];
  k.r = Eigen::Map<const Eigen::VectorXf>(descriptor(i), nr_);
  k.weight = weights_[i];
  return k;
}

double KernelDensity::descriptor_sq_dist(std::size_t j, const float* r) const {
  const float* rj = descriptors_.data() + j * nr_;
  double s = 0;
  for (int k = 0; k < nr_; ++k) {
    const double d = static_cast<double>(r[k]) - rj[k];
    s += d * d;
  }
  return s;
}

double KernelDensity::sum_near(const Eigen::Vector3d& p, const Eigen::Quaterniond& q_in,
                               const float* r, bool use_r, double* log_scale) const {
  require_finalized();
  const Eigen::Quaterniond q = q_in.normalized();
  const double kappa = bw_.kappa;
  double acc = 0;
  grid_.for_each_range(p, std::sqrt(cut_p2_), [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t j = b; j < e; ++j) {
      const double d2 = (positions_[j] - p).squaredNorm();
      if (d2 > cut_p2_) continue;
      const double t = std::abs(orientations_[j].dot(q));
      if (t < cut_q_) continue;
      double exponent = -d2 * inv_2sp2_ + kappa * (t - 1.0);
      if (use_r) {
        const double dr2 = descriptor_sq_dist(j, r);
        if (dr2 > cut_r2_) continue;
        exponent -= dr2 * inv_2sr2_;
      }
      acc += weights_[j] * antipodal_factor(kappa, t) * std::exp(exponent);
    }
  });
  *log_scale = log_norm_p_ + log_norm_q_peak_ + (use_r ? log_norm_r_ : 0.0);
  return acc;
}

double KernelDensity::pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                          const float* r) const {
  double log_scale;
  const double s = sum_near(p, q, r, nr_ > 0, &log_scale);
  return s * std::exp(log_scale);
}

double KernelDensity::log_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                              const float* r) const {
  double log_scale;
  const double s = sum_near(p, q, r, nr_ > 0, &log_scale);
  return s > 0 ? std::log(s) + log_scale : kNegInf;
}

double KernelDensity::pdf_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
  double log_scale;
  const double s = sum_near(p, q, nullptr, false, &log_scale);
  return s * std::exp(log_scale);
}

double KernelDensity::log_pdf_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
  double log_scale;
  const double s = sum_near(p, q, nullptr, false, &log_scale);
  return s > 0 ? std::log(s) + log_scale : kNegInf;
}

double KernelDensity::log_pdf_descriptor(const float* r) const {
  require_finalized();
  if (nr_ == 0) return 0.0;
  double acc = 0;
  for (std::size_t j = 0; j < weights_.size(); ++j) {
    const double dr2 = descriptor_sq_dist(j, r);
    if (dr2 <= cut_r2_) acc += weights_[j] * std::exp(-dr2 * inv_2sr2_);
  }
  return acc > 0 ? std::log(acc) + log_norm_r_ : kNegInf;
}

double KernelDensity::pdf_descriptor(const float* r) const {
  return std::exp(log_pdf_descriptor(r));
}

double KernelDensity::conditional_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                      const float* r) const {
  const double lr = log_pdf_descriptor(r);
  if (lr == kNegInf) return 0.0;
  return std::exp(log_pdf(p, q, r) - lr);
}

double KernelDensity::log_pdf_exact(const Eigen::Vector3d& p, const Eigen::Quaterniond& q_in,
                                    const float* r) const {
  require_finalized();
  const Eigen::Quaterniond q = q_in.normalized();
  const double log_c4 = vmf_log_normaliser(bw_.kappa);
  double best = kNegInf;
  std::vector<double> terms(weights_.size());
  for (std::size_t j = 0; j < weights_.size(); ++j) {
    const double t = std::abs(orientations_[j].dot(q));
    double v = std::log(weights_[j]) + log_norm_p_ - (positions_[j] - p).squaredNorm() * inv_2sp2_ +
               log_c4 + bw_.kappa * t + std::log1p(std::exp(-2 * bw_.kappa * t)) - std::log(2.0);
    if (nr_ > 0) v += log_norm_r_ - descriptor_sq_dist(j, r) * inv_2sr2_;
    terms[j] = v;
    best = std::max(best, v);
  }
  double s = 0;
  for (double v : terms) s += std::exp(v - best);
  return best + std::log(s);
}

std::size_t KernelDensity::sample_kernel(Rng& rng) const {
  require_finalized();
  const std::size_t n = cumulative_.size();
  const double total = cumulative_.back();
  const double u = rng.uniform() * total;
  const std::size_t m = guide_.size();
  std::size_t i = guide_[std::min(m - 1, static_cast<std::size_t>(u / total * static_cast<double>(m)))];
  // The guide is only a start: settle on the first prefix sum above u exactly.
  while (i > 0 && cumulative_[i - 1] > u) --i;
  while (i < n && cumulative_[i] <= u) ++i;
  return std::min(i, n - 1);
}

void KernelDensity::sample_from_kernel(std::size_t j, Rng& rng, Eigen::Vector3d* p,
                                       Eigen::Quaterniond* q, float* r) const {
  require_finalized();
  if (p) {
    const double s = bw_.sigma_p;
    *p = positions_[j] + Eigen::Vector3d(rng.normal(0, s), rng.normal(0, s), rng.normal(0, s));
  }
  if (q) *q = sample_antipodal_vmf(orientations_[j], bw_.kappa, rng);
  if (r)
    for (int k = 0; k < nr_; ++k)
      r[k] = static_cast<float>(descriptors_[j * nr_ + k] + rng.normal(0, bw_.sigma_r));
}

void KernelDensity::sample(Rng& rng, Eigen::Vector3d* p, Eigen::Quaterniond* q, float* r) const {
  sample_from_kernel(sample_kernel(rng), rng, p, q, r);
}

bool KernelDensity::sample_given_descriptor(const float* r, Rng& rng, Eigen::Vector3d* p,
                                            Eigen::Quaterniond* q) const {
  require_finalized();
  if (nr_ == 0) {
    sample(rng, p, q, nullptr);
    return true;
  }
  auto weight = [&](std::size_t j) {
    const double dr2 = descriptor_sq_dist(j, r);
    return dr2 <= cut_r2_ ? weights_[j] * std::exp(-dr2 * inv_2sr2_) : 0.0;
  };
  double total = 0;
  for (std::size_t j = 0; j < weights_.size(); ++j) total += weight(j);
  if (!(total > 0)) return false;
  const double u = rng.uniform() * total;
  double acc = 0;
  std::size_t chosen = weights_.size() - 1;
  for (std::size_t j = 0; j < weights_.size(); ++j) {
    const double w = weight(j);
    acc += w;
    if (w > 0 && acc > u) {
      chosen = j;
      break;
    }
    if (w > 0) chosen = j;  // the last kernel of positive weight, against rounding
  }
  sample_from_kernel(chosen, rng, p, q, nullptr);
  return true;
}

ConditionalSampler::ConditionalSampler(const KernelDensity& density, const float* r)
    : density_(&density) {
  density.require_finalized();
  double acc = 0;
  for (std::size_t j = 0; j < density.size(); ++j) {
    double w = density.weight(j);
    if (density.descriptor_dim() > 0) {
      const double dr2 = density.descriptor_sq_dist(j, r);
      if (dr2 > density.cut_r2_) continue;
      w *= std::exp(-dr2 * density.inv_2sr2_);
    }
    if (!(w > 0)) continue;
    index_.push_back(static_cast<std::uint32_t>(j));
    cumulative_.push_back(acc += w);
  }
  total_ = acc;
  pdf_r_ = acc > 0 ? acc * std::exp(density.log_norm_r_) : 0.0;
}

void ConditionalSampler::sample(Rng& rng, Eigen::Vector3d* p, Eigen::Quaterniond* q) const {
  if (!valid()) throw std::logic_error("ConditionalSampler::sample without a matching kernel");
  const double u = rng.uniform() * total_;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  const std::size_t k = std::min<std::size_t>(it - cumulative_.begin(), index_.size() - 1);
  density_->sample_from_kernel(index_[k], rng, p, q, nullptr);
}

}  // namespace gengrasp
