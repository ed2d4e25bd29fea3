// Distances between contact models (Eqs. 18-22, Kopicki 2019).
//
// Kernels are compared by where the surface lies relative to the link: the
// positions and normals of u^-1 (SurfacePatch). Descriptors and weights are
// ignored, as in the paper.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/learning/contact_model.h"

namespace gengrasp {

struct ModelDistanceParams {
  double w_lin = 1.0;    // weight of |p_x - p_y|^2 [1/m^2]
  double w_ang = 0.01;   // weight of 1 - n_x . n_y
  // Nearest neighbours are searched within this radius; a kernel with none
  // there costs cap() = w_lin r^2 + 2 w_ang, the most a neighbour at the
  // radius could cost (Golem searches 5 mm and also caps unmatched kernels).
  // d_kd is thereby truncated at cap(): exact below it.
  double search_radius = 0.01;  // m
  int threads = 0;              // all-pairs workers; 0 = hardware threads
  double cap() const { return w_lin * search_radius * search_radius + 2.0 * w_ang; }
};

// Eq. 18: d_k(x, y) = w_lin |p_x - p_y|^2 + w_ang (1 - n_x . n_y).
double kernel_distance(const Eigen::Vector3f& p_x, const Eigen::Vector3f& n_x,
                       const Eigen::Vector3f& p_y, const Eigen::Vector3f& n_y,
                       const ModelDistanceParams& params);

// Eq. 20: d_kd(x, M) = min over kernels y of M of d_k(x, y) (truncated at cap()).
double kernel_to_patch_distance(const Eigen::Vector3f& p_x, const Eigen::Vector3f& n_x,
                                const SurfacePatch& M, const ModelDistanceParams& params);

// Eq. 21: d_dd(M_i, M_j) = mean over kernels x of M_i of d_kd(x, M_j).
double patch_divergence(const SurfacePatch& Mi, const SurfacePatch& Mj,
                        const ModelDistanceParams& params);

// Eq. 22: d(M_i, M_j) = max(d_dd(M_i, M_j), d_dd(M_j, M_i)).
double patch_distance(const SurfacePatch& Mi, const SurfacePatch& Mj,
                      const ModelDistanceParams& params);

// The symmetric distance matrix of Eq. 22 over all pairs, computed in
// parallel (Alg. 1 lines 14-17). Deterministic whatever the thread count.
Eigen::MatrixXd all_pairs_distances(const std::vector<const SurfacePatch*>& models,
                                    const ModelDistanceParams& params);

}  // namespace gengrasp
