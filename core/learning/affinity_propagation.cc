#include "core/learning/affinity_propagation.h"

#include "core/common/check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/random.h"

namespace gengrasp {

double choose_preference(const Eigen::MatrixXd& S, const AffinityPropagationParams& params) {
  if (params.preference_mode == PreferenceMode::kValue) return params.preference;
  const Eigen::Index n = S.rows();
  std::vector<double> off;
  off.reserve(static_cast<size_t>(n * (n - 1)));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k)
      if (i != k) off.push_back(S(i, k));
  if (off.empty()) return 0.0;
  double value;
  if (params.preference_mode == PreferenceMode::kMinimum) {
    value = *std::min_element(off.begin(), off.end());
  } else {
    const size_t mid = off.size() / 2;
    std::nth_element(off.begin(), off.begin() + static_cast<long>(mid), off.end());
    value = off[mid];
    if (off.size() % 2 == 0) {
      const double lower = *std::max_element(off.begin(), off.begin() + static_cast<long>(mid));
      value = 0.5 * (value + lower);
    }
  }
  return value * params.preference_scale;
}

namespace {

// Responsibilities: R(i,k) = S(i,k) - max_{k' != k} (A(i,k') + S(i,k')).
void update_responsibilities(const Eigen::MatrixXd& S, const Eigen::MatrixXd& A, double damping,
                             Eigen::MatrixXd& R) {
  const Eigen::Index n = S.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double best = -std::numeric_limits<double>::infinity(), second = best;
    Eigen::Index best_k = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double v = A(i, k) + S(i, k);
      if (v > best) {
        second = best;
        best = v;
        best_k = k;
      } else if (v > second) {
        second = v;
      }
    }
    for (Eigen::Index k = 0; k < n; ++k) {
      const double update = S(i, k) - (k == best_k ? second : best);
      R(i, k) = damping * R(i, k) + (1.0 - damping) * update;
    }
  }
}

// Availabilities: A(i,k) = min(0, R(k,k) + sum_{i' not in {i,k}} max(0, R(i',k)));
// A(k,k) = sum_{i' != k} max(0, R(i',k)).
void update_availabilities(const Eigen::MatrixXd& R, double damping, Eigen::MatrixXd& A) {
  const Eigen::Index n = R.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    double positive_sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (i != k) positive_sum += std::max(0.0, R(i, k));
    for (Eigen::Index i = 0; i < n; ++i) {
      double update;
      if (i == k) {
        update = positive_sum;
      } else {
        update = std::min(0.0, R(k, k) + positive_sum - std::max(0.0, R(i, k)));
      }
      A(i, k) = damping * A(i, k) + (1.0 - damping) * update;
    }
  }
}

}  // namespace

AffinityPropagationResult affinity_propagation(const Eigen::MatrixXd& S_in,
                                               const AffinityPropagationParams& params, Rng& rng) {
  GENGRASP_CHECK(S_in.rows() == S_in.cols(), "the similarity matrix must be square");
  GENGRASP_CHECK(params.damping >= 0.5 && params.damping < 1.0, "damping must be in [0.5, 1)");
  const Eigen::Index n = S_in.rows();
  AffinityPropagationResult result;
  if (n == 0) return result;
  result.preference = choose_preference(S_in, params);
  if (n == 1) {
    result.exemplars = {0};
    result.assignment = {0};
    result.converged = true;
    return result;
  }

  Eigen::MatrixXd S = S_in;
  for (Eigen::Index i = 0; i < n; ++i) S(i, i) = result.preference;
  const double range = std::max(1e-300, S.maxCoeff() - S.minCoeff());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < n; ++k) S(i, k) += params.tie_noise * range * rng.uniform();

  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n), A = Eigen::MatrixXd::Zero(n, n);
  std::vector<char> is_exemplar(static_cast<size_t>(n), 0), previous(static_cast<size_t>(n), 0);
  int unchanged = 0;
  for (int it = 0; it < params.max_iterations; ++it) {
    update_responsibilities(S, A, params.damping, R);
    update_availabilities(R, params.damping, A);
    bool any = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      is_exemplar[static_cast<size_t>(k)] = (R(k, k) + A(k, k)) > 0.0;
      any = any || is_exemplar[static_cast<size_t>(k)];
    }
    result.iterations = it + 1;
    if (any && is_exemplar == previous) {
      if (++unchanged >= params.convergence_iterations) {
        result.converged = true;
        break;
      }
    } else {
      unchanged = 0;
    }
    previous = is_exemplar;
  }

  for (Eigen::Index k = 0; k < n; ++k)
    if (is_exemplar[static_cast<size_t>(k)]) result.exemplars.push_back(static_cast<int>(k));
  if (result.exemplars.empty()) {
    // No exemplar emerged (oscillation): fall back to the point with the best
    // self-evidence, so every point still gets a cluster.
    Eigen::Index best = 0;
    (R.diagonal() + A.diagonal()).maxCoeff(&best);
    result.exemplars.push_back(static_cast<int>(best));
  }
  result.assignment.assign(static_cast<size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    int best_c = 0;
    double best_s = -std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < result.exemplars.size(); ++c) {
      const int e = result.exemplars[c];
      if (e == i) {
        best_c = static_cast<int>(c);
        break;
      }
      if (S_in(i, e) > best_s) {
        best_s = S_in(i, e);
        best_c = static_cast<int>(c);
      }
    }
    result.assignment[static_cast<size_t>(i)] = best_c;
  }
  return result;
}

}  // namespace gengrasp
