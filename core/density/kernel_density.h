// Kernel densities over position x orientation x surface descriptor
// (paper Sec. 4.1, Eqs. 2-7).
//
//   pdf(x) = sum_j w_j K(x | x_j, sigma),  sum_j w_j = 1            (Eq. 2)
//   x = (p, q, r), sigma = (sigma_p, kappa, sigma_r)                 (Eq. 3)
//   K = N_3(p | p_j, sigma_p) Theta(q | q_j, kappa) N_Nr(r | r_j, sigma_r)  (Eq. 4)
//   Theta: antipodal von Mises-Fisher on S^3 (Eq. 5, vmf.h)
//   pdf(r) = sum_j w_j N_Nr(r | r_j, sigma_r)                        (Eq. 6)
//   pdf(p, q | r) = pdf(p, q, r) / pdf(r)                            (Eq. 7)
//
// N_n are isotropic Gaussians; one bandwidth for all kernels of a density.
// Nr may be 0 (a density over poses only). Densities are w.r.t. the Lebesgue
// measure on R^3 x R^Nr and the surface measure of S^3 (area 2 pi^2).
//
// Usage: add kernels, finalize(bandwidth) (normalises the weights, drops
// zero-weight kernels, reorders kernels by grid cell and builds the spatial
// index), then evaluate and sample. Evaluation is const, allocates nothing
// and is thread-safe. It skips kernels beyond the cut-offs (DensityCutoffs):
// with the defaults the position or orientation factor of a skipped kernel is
// below e^-8 of its peak, or its descriptor lies where N_Nr has almost no
// mass. For Nr <= 2 the absolute error is below e^-8 times the kernel peak
// value K(mu | mu) (the relative error where the density is low can be larger).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cloud/spatial_grid.h"
#include "core/common/random.h"

namespace gengrasp {

struct KernelBandwidth {
  double sigma_p = 0.005;  // m: standard deviation of the position Gaussian N_3
  double kappa = 100.0;    // concentration of Theta (about 0.2 rad per axis; see vmf.h)
  double sigma_r = 1.0;    // standard deviation of the descriptor Gaussian N_Nr, descriptor units
};

struct DensityCutoffs {
  double position_sigmas = 4.0;     // skip kernels with |p - p_j| > this * sigma_p
  double orientation_log = 8.0;     // skip kernels with kappa (1 - |q . q_j|) > this
  // Skip kernels with |r - r_j| > (sqrt(Nr) + this) * sigma_r: N_Nr's mass lies
  // near radius sqrt(Nr) sigma_r (33-D FPFH: ~5.7 sigma_r), and beyond this
  // cut-off it is below ~1e-6.
  double descriptor_sigmas = 4.0;
};

// One kernel, as added or as read back.
struct Kernel {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::VectorXf r;    // descriptor (size Nr)
  double weight = 1.0;  // normalised by finalize
};

class KernelDensity {
 public:
  explicit KernelDensity(int descriptor_dim = 0);

  // Building. Weights need not sum to one; finalize normalises them.
  void reserve(std::size_t n);
  void add(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r,
           double weight = 1.0);
  void add(const Kernel& kernel);
  // Normalises the weights (Eq. 2), stores the bandwidth and cut-offs and builds
  // the spatial index. Throws std::invalid_argument when there is no kernel of
  // positive weight or a bandwidth is not positive. May be called again.
  void finalize(const KernelBandwidth& bandwidth, const DensityCutoffs& cutoffs = {});

  bool finalized() const { return finalized_; }
  std::size_t size() const { return weights_.size(); }
  bool empty() const { return weights_.empty(); }
  int descriptor_dim() const { return nr_; }
  const KernelBandwidth& bandwidth() const { return bw_; }
  const DensityCutoffs& cutoffs() const { return cut_; }

  // Kernel i (after finalize: in grid order; source_index(i) is its insertion index).
  Kernel kernel(std::size_t i) const;
  const Eigen::Vector3d& position(std::size_t i) const { return positions_[i]; }
  const Eigen::Quaterniond& orientation(std::size_t i) const { return orientations_[i]; }
  const float* descriptor(std::size_t i) const { return descriptors_.data() + i * nr_; }
  double weight(std::size_t i) const { return weights_[i]; }
  std::size_t source_index(std::size_t i) const { return source_[i]; }

  // Eq. 2 with Eq. 4 kernels at x = (p, q, r); r has descriptor_dim() values
  // (ignored when Nr = 0). Zero / -inf when no kernel is within the cut-offs.
  double pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r) const;
  double log_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r) const;

  // The pose marginal pdf(p, q) = integral of pdf(p, q, r) dr.
  double pdf_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const;
  double log_pdf_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const;

  // The descriptor marginal pdf(r) (Eq. 6); a scan over all kernels, O(N Nr).
  double pdf_descriptor(const float* r) const;
  double log_pdf_descriptor(const float* r) const;

  // pdf(p, q | r) (Eq. 7). Zero when pdf(r) is zero.
  double conditional_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                         const float* r) const;

  // Eq. 2 without index or cut-offs, summing every kernel: the reference for tests.
  double log_pdf_exact(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r) const;

  // A kernel index drawn with probability w_j: the first whose prefix sum of
  // weights exceeds one uniform draw (a guide table starts the search next to it).
  std::size_t sample_kernel(Rng& rng) const;
  // A sample of kernel j: p ~ N_3(p_j, sigma_p), q ~ Theta(q_j, kappa),
  // r ~ N_Nr(r_j, sigma_r) (r may be null to skip it).
  void sample_from_kernel(std::size_t j, Rng& rng, Eigen::Vector3d* p, Eigen::Quaterniond* q,
                          float* r) const;
  // A sample of the whole density.
  void sample(Rng& rng, Eigen::Vector3d* p, Eigen::Quaterniond* q, float* r) const;

  // A sample of pdf(p, q | r) (Eq. 7): a kernel drawn with weight
  // w_j N(r | r_j, sigma_r) (descriptor cut-off applied), then its pose factors.
  // Two scans over the kernels, no allocation. Returns false (outputs
  // untouched) when no kernel's descriptor is within the cut-off of r.
  bool sample_given_descriptor(const float* r, Rng& rng, Eigen::Vector3d* p,
                               Eigen::Quaterniond* q) const;

 private:
  friend class ConditionalSampler;
  void require_finalized() const;
  // Sum over kernels near p of w_j exp(exponent_j) with the descriptor
  // factor when use_r; the log of the common peak factor goes to *log_scale.
  double sum_near(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const float* r,
                  bool use_r, double* log_scale) const;
  // |r - r_j|^2.
  double descriptor_sq_dist(std::size_t j, const float* r) const;

  int nr_ = 0;
  bool finalized_ = false;
  KernelBandwidth bw_;
  DensityCutoffs cut_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Quaterniond> orientations_;
  std::vector<float> descriptors_;  // size() * nr_
  std::vector<double> weights_;
  std::vector<double> cumulative_;  // prefix sums of weights_, for sampling
  // guide_[b]: the first kernel whose prefix sum exceeds b / guide_.size() of the total.
  std::vector<std::uint32_t> guide_;
  std::vector<std::size_t> source_;
  std::size_t added_ = 0;  // kernels ever added: the next insertion index
  SpatialGrid grid_;
  // Precomputed constants.
  double log_norm_p_ = 0, log_norm_q_peak_ = 0, log_norm_r_ = 0;
  double inv_2sp2_ = 0, inv_2sr2_ = 0, cut_p2_ = 0, cut_r2_ = 0, cut_q_ = 0;
};

// Repeated sampling of pdf(p, q | r) for one r (Eq. 7): the conditional
// kernel weights are computed once (O(N Nr)), each sample is O(log N).
class ConditionalSampler {
 public:
  ConditionalSampler(const KernelDensity& density, const float* r);
  // False when no kernel's descriptor is within the cut-off of r.
  bool valid() const { return total_ > 0; }
  // pdf(r) of the density at this r (Eq. 6).
  double descriptor_pdf() const { return pdf_r_; }
  void sample(Rng& rng, Eigen::Vector3d* p, Eigen::Quaterniond* q) const;

 private:
  const KernelDensity* density_;
  std::vector<std::uint32_t> index_;
  std::vector<double> cumulative_;
  double total_ = 0, pdf_r_ = 0;
};

}  // namespace gengrasp
