// Hand-configuration model C^g of one demonstrated grasp (Eqs. 25-26, Kopicki 2019).
//
// Kernels lie on the line h_c(gamma) = (1 - gamma) h^g + gamma h^t for
// regularly spaced gamma in [-beta, beta]; gamma < 0 extrapolates past the
// grasp (a squeeze). Weights exp(-alpha ||h_c(gamma) - h^g||^2), normalised.
// Because the kernels are collinear and isotropic, the density factors into a
// Gaussian across the line times a 1-D sum along it; that sum is taken from
// its largest term outwards by products, to 1e-18 of the largest term: exact
// to rounding, no exp per kernel and no allocation.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gengrasp {

class Rng;

struct HandConfigParams {
  double alpha = 100.0;    // weight falloff, per squared joint-space unit (rad^2)
  double beta = 1.0;       // gamma range [-beta, beta]
  int num_kernels = 1000;  // N_C, kernels along the line
  double sigma = 0.0157;   // isotropic kernel standard deviation (rad), as in Golem
  double cutoff_sigmas = 6.0;  // unused since log_density sums exactly; kept in the model format
};

class HandConfigModel {
 public:
  HandConfigModel() = default;
  // h_grasp: h^g, the configuration at contact; h_approach: h^t, one recorded
  // shortly before contact. Both of size D (actuated joints).
  HandConfigModel(const Eigen::VectorXd& h_grasp, const Eigen::VectorXd& h_approach,
                  const HandConfigParams& params = {});

  int dim() const { return static_cast<int>(h_grasp_.size()); }
  const HandConfigParams& params() const { return params_; }
  const Eigen::VectorXd& grasp() const { return h_grasp_; }
  const Eigen::VectorXd& approach() const { return h_approach_; }

  // Eq. 25: h_c(gamma).
  Eigen::VectorXd config_at(double gamma) const;
  // gamma of kernel j and its normalised weight (Eq. 26).
  double kernel_gamma(int j) const;
  double kernel_weight(int j) const { return weights_[static_cast<size_t>(j)]; }

  // log C^g(h) (Eq. 26) including the Gaussian normaliser.
  double log_density(const Eigen::VectorXd& h) const;
  // The same, summing every kernel: the reference for tests.
  double log_density_brute_force(const Eigen::VectorXd& h) const;

  // Draws a configuration: a kernel by weight, then Gaussian noise; clamped to
  // [lower, upper] when those are given (size D).
  Eigen::VectorXd sample(Rng& rng, const Eigen::VectorXd* lower = nullptr,
                         const Eigen::VectorXd* upper = nullptr) const;

 private:
  HandConfigParams params_;
  Eigen::VectorXd h_grasp_, h_approach_, direction_;  // direction_ = h^t - h^g
  double length_ = 0.0;                               // ||h^t - h^g||
  double log_total_ = 0.0;                            // log of the weights' sum before normalising
  std::vector<double> weights_, cumulative_;
};

}  // namespace gengrasp
