// Contact-model merging: clustering by affinity propagation on the distances of
// Eq. 22 and cluster prototypes (Eqs. 23-24, Alg. 1 lines 14-22, Kopicki 2019).
#pragma once

#include <vector>

#include "core/learning/affinity_propagation.h"
#include "core/learning/grasp_model.h"
#include "core/learning/model_distance.h"

namespace gengrasp {

class Rng;

struct PrototypeParams {
  // Eq. 24: w_k = exp(-xi d(exemplar, member) / d_scale). The paper's xi = 1 is
  // unit-dependent; d_scale = ModelDistanceParams::cap() makes distances
  // dimensionless in [0, 1], so xi = 1 weighs the farthest member e^-1 of the exemplar.
  double xi = 1.0;
  // A prototype with more kernels than this is resampled (Monte Carlo, as the
  // paper evaluates the mixture) to this many; fewer are kept exactly.
  int max_kernels = 4000;
};

struct ClusteringResult {
  std::vector<int> prototype_of;             // per model
  std::vector<ContactPrototype> prototypes;  // with members, weights, densities
  AffinityPropagationResult ap;              // the clustering itself (empty without merging)
  Eigen::MatrixXd distances;                 // Eq. 22 (empty without merging)
  // Wall-clock seconds of the three steps.
  double distances_s = 0.0, clustering_s = 0.0, prototypes_s = 0.0;
};

// Merging on: all-pairs distances, affinity propagation on similarities -d,
// one prototype per cluster. Merging off: one prototype per model.
ClusteringResult cluster_contact_models(const std::vector<ContactModel>& models, bool merging,
                                        const ModelDistanceParams& distance,
                                        const AffinityPropagationParams& clustering,
                                        const PrototypeParams& params, Rng& rng);

// Eqs. 23-24: the prototype of a cluster from its members and their distances to the exemplar.
ContactPrototype make_prototype(const std::vector<ContactModel>& models, int exemplar,
                                const std::vector<int>& members,
                                const std::vector<double>& distance_to_exemplar, double d_scale,
                                const PrototypeParams& params, Rng& rng);

}  // namespace gengrasp
