// The von Mises-Fisher distribution on S^3 (unit quaternions) and its
// antipodal form, the orientation factor Theta of the kernel (Eq. 5):
//
//   Theta(q | mu, k) = C_4(k) (e^{k mu.q} + e^{-k mu.q}) / 2,
//   C_4(k) = k / (4 pi^2 I_1(k)),
//
// a density on S^3 with respect to its surface measure (total area 2 pi^2),
// identical for q and -q, hence a density over rotations. k is a
// concentration, not a standard deviation: for large k the rotation vector
// of mu^-1 q has a standard deviation of about 2 / sqrt(k) rad per axis
// (vmf_kappa_for_rotation_stddev). I_nu is the modified Bessel function of
// the first kind, evaluated exponentially scaled so nothing overflows for
// large k (asymptotic expansion for k >= 30, power series below).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/random.h"

namespace gengrasp {

// log(e^{-x} I_nu(x)) for nu in {0, 1, 2} and x >= 0 (-inf for nu > 0 at x = 0).
double log_bessel_i_scaled(int nu, double x);

// log C_4(k) = log k - log(4 pi^2) - log I_1(k) (Eq. 5); -log(2 pi^2) at k = 0.
double vmf_log_normaliser(double kappa);

// E[mu . q] for q ~ vMF(mu, k) on S^3: A_4(k) = I_2(k) / I_1(k) (~ k / 4 for
// small k, ~ 1 - 3 / (2k) for large k).
double vmf_mean_resultant_length(double kappa);

// The concentration whose rotation-vector standard deviation per axis is
// about `sigma` rad for small sigma: k = 4 / sigma^2.
double vmf_kappa_for_rotation_stddev(double sigma);

// log Theta(q | mu, k) (Eq. 5); q and mu unit quaternions.
double antipodal_vmf_log_pdf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& mu,
                             double kappa);
inline double antipodal_vmf_pdf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& mu,
                                double kappa) {
  return std::exp(antipodal_vmf_log_pdf(q, mu, kappa));
}

// The (one-sided) vMF density C_4(k) e^{k mu.q}, in log form.
double vmf_log_pdf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& mu, double kappa);

// A sample of vMF(mu, k) on S^3 by Wood's rejection algorithm (Wood 1994),
// i.e. mu . q distributed as the vMF implies, the rest uniform.
Eigen::Quaterniond sample_vmf(const Eigen::Quaterniond& mu, double kappa, Rng& rng);

// A sample of Theta(. | mu, k): a vMF sample with a random sign.
Eigen::Quaterniond sample_antipodal_vmf(const Eigen::Quaterniond& mu, double kappa, Rng& rng);

// Uniform on S^3 (a uniformly random rotation).
Eigen::Quaterniond random_unit_quaternion(Rng& rng);

}  // namespace gengrasp
