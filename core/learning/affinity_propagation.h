// Affinity propagation clustering (Frey & Dueck, Science 2007), used to merge
// contact models into prototypes (Alg. 1 lines 14-22, Kopicki 2019).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gengrasp {

class Rng;

enum class PreferenceMode {
  kMedian,   // median of the off-diagonal similarities (Frey & Dueck's default)
  kMinimum,  // minimum similarity: fewer, larger clusters
  kValue,    // AffinityPropagationParams::preference
};

struct AffinityPropagationParams {
  double damping = 0.9;             // lambda in [0.5, 1): new = lambda*old + (1-lambda)*update
  int max_iterations = 2000;        // hard stop
  int convergence_iterations = 50;  // exemplars unchanged this many iterations => converged
  PreferenceMode preference_mode = PreferenceMode::kMedian;
  double preference = 0.0;          // used when preference_mode == kValue
  // Multiplier on the preference chosen by mode: < 1 gives more clusters when
  // similarities are negative. 1 keeps the plain median.
  double preference_scale = 1.0;
  // Tiny noise relative to the similarity range, to break degenerate ties
  // (as Frey & Dueck do); drawn from the Rng, so results repeat.
  double tie_noise = 1e-9;
};

struct AffinityPropagationResult {
  std::vector<int> exemplars;   // indices of exemplar points, ascending
  std::vector<int> assignment;  // per point: index into `exemplars`
  int iterations = 0;
  bool converged = false;
  double preference = 0.0;      // the preference actually used
};

// Clusters n points given the n x n similarity matrix S (higher = more
// similar; the diagonal is ignored and replaced by the preference).
// Deterministic for a given Rng state.
AffinityPropagationResult affinity_propagation(const Eigen::MatrixXd& S,
                                               const AffinityPropagationParams& params, Rng& rng);

// The preference the given mode picks for S (off-diagonal entries only).
double choose_preference(const Eigen::MatrixXd& S, const AffinityPropagationParams& params);

}  // namespace gengrasp
