#include "core/learning/prototype.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/random.h"
#include "core/common/stopwatch.h"

namespace gengrasp {

ContactPrototype make_prototype(const std::vector<ContactModel>& models, int exemplar,
                                const std::vector<int>& members,
                                const std::vector<double>& distance_to_exemplar, double d_scale,
                                const PrototypeParams& params, Rng& rng) {
  ContactPrototype proto;
  proto.exemplar = exemplar;
  proto.members = members;
  double total = 0.0;
  for (double d : distance_to_exemplar) {
    proto.member_weights.push_back(std::exp(-params.xi * d / d_scale));  // Eq. 24
    total += proto.member_weights.back();
  }
  for (double& w : proto.member_weights) w /= total;

  const KernelDensity& ref = models[static_cast<size_t>(exemplar)].density;
  const int nr = ref.descriptor_dim();
  proto.density = KernelDensity(nr);
  size_t all = 0;
  for (int m : members) all += models[static_cast<size_t>(m)].density.size();
  if (static_cast<int>(all) <= params.max_kernels) {
    // Eq. 23 exactly: every member's kernels, weighted by P(k | C_l) w_j.
    proto.density.reserve(all);
    for (size_t k = 0; k < members.size(); ++k) {
      const KernelDensity& M = models[static_cast<size_t>(members[k])].density;
      for (size_t j = 0; j < M.size(); ++j)
        proto.density.add(M.position(j), M.orientation(j), M.descriptor(j),
                          proto.member_weights[k] * M.weight(j));
    }
  } else {
    // Eq. 23 by Monte Carlo: draw a member by P(k | C_l), then its kernel by weight.
    std::vector<double> cumulative;
    double run = 0.0;
    for (double w : proto.member_weights) cumulative.push_back(run += w);
    proto.density.reserve(static_cast<size_t>(params.max_kernels));
    for (int s = 0; s < params.max_kernels; ++s) {
      const double u = rng.uniform() * run;
      const size_t k = std::min<size_t>(
          static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()),
          members.size() - 1);
      const KernelDensity& M = models[static_cast<size_t>(members[k])].density;
      const size_t j = M.sample_kernel(rng);
      proto.density.add(M.position(j), M.orientation(j), M.descriptor(j), 1.0);
    }
  }
  proto.density.finalize(ref.bandwidth(), ref.cutoffs());
  ContactModel tmp;
  tmp.density = proto.density;
  rebuild_patch(tmp, 0.01);
  proto.patch = std::move(tmp.patch);
  return proto;
}

ClusteringResult cluster_contact_models(const std::vector<ContactModel>& models, bool merging,
                                        const ModelDistanceParams& distance,
                                        const AffinityPropagationParams& clustering,
                                        const PrototypeParams& params, Rng& rng) {
  ClusteringResult out;
  const int n = static_cast<int>(models.size());
  out.prototype_of.assign(static_cast<size_t>(n), -1);
  auto t0 = std::chrono::steady_clock::now();
  if (!merging) {
    for (int i = 0; i < n; ++i) {
      out.prototype_of[static_cast<size_t>(i)] = i;
      out.prototypes.push_back(make_prototype(models, i, {i}, {0.0}, distance.cap(), params, rng));
    }
    out.prototypes_s = seconds_since(t0);
    return out;
  }
  std::vector<const SurfacePatch*> patches;
  for (const auto& m : models) patches.push_back(&m.patch);
  out.distances = all_pairs_distances(patches, distance);
  out.distances_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  out.ap = affinity_propagation(-out.distances, clustering, rng);
  out.clustering_s = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  for (size_t c = 0; c < out.ap.exemplars.size(); ++c) {
    const int e = out.ap.exemplars[c];
    std::vector<int> members;
    std::vector<double> d;
    for (int i = 0; i < n; ++i)
      if (out.ap.assignment[static_cast<size_t>(i)] == static_cast<int>(c)) {
        members.push_back(i);
        d.push_back(out.distances(e, i));
        out.prototype_of[static_cast<size_t>(i)] = static_cast<int>(c);
      }
    out.prototypes.push_back(make_prototype(models, e, members, d, distance.cap(), params, rng));
  }
  out.prototypes_s = seconds_since(t0);
  return out;
}

}  // namespace gengrasp
