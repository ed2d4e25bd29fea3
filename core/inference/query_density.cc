#include "core/common/parallel.h"
#include "core/inference/query_density.h"

#include <algorithm>
#include <cmath>

#include "core/common/random.h"
#include "core/density/vmf.h"

namespace gengrasp {

double transformed_divergence(const SurfacePatch& patch, const std::vector<int>& subset,
                              const Pose& X_WL, const SurfaceLookup& test) {
  if (subset.empty()) return 1.0;
  const Eigen::Matrix3f R = X_WL.linear().cast<float>();
  const Eigen::Vector3f t = X_WL.translation().cast<float>();
  double sum = 0.0;
  for (int k : subset) {
    const Eigen::Vector3f p_W = R * patch.p_L[static_cast<size_t>(k)] + t;
    const Eigen::Vector3f n_W = R * patch.n_L[static_cast<size_t>(k)];
    sum += test.kernel_distance(p_W, n_W);
  }
  return sum / (static_cast<double>(subset.size()) * test.cap());
}

namespace {

// Draws kernel k of M with probability w_k N(r | r_k, sigma_r) (Eq. 7) by
// rejection: propose by weight, accept with the descriptor factor.
bool draw_conditional_kernel(const KernelDensity& M, const float* r, int tries,
                             Rng& rng, std::size_t* k) {
  const int nr = M.descriptor_dim();
  const double inv2s2 = 0.5 / (M.bandwidth().sigma_r * M.bandwidth().sigma_r);
  for (int t = 0; t < tries; ++t) {
    const std::size_t j = M.sample_kernel(rng);
    const float* rj = M.descriptor(j);
    double d2 = 0.0;
    for (int i = 0; i < nr; ++i) d2 += double(r[i] - rj[i]) * double(r[i] - rj[i]);
    if (rng.uniform() < std::exp(-d2 * inv2s2)) {
      *k = j;
      return true;
    }
  }
  return false;
}

// Indices of the poses sorted by the Morton code of their positions on a 1 cm grid.
std::vector<std::size_t> spatial_order(const std::vector<Pose>& poses) {
  Eigen::AlignedBox3d box;
  for (const Pose& X : poses) box.extend(X.translation());
  auto spread = [](std::uint64_t v) {  // 21 bits to every third of 63
    v &= 0x1FFFFF;
    v = (v | v << 32) & 0x1F00000000FFFFULL;
    v = (v | v << 16) & 0x1F0000FF0000FFULL;
    v = (v | v << 8) & 0x100F00F00F00F00FULL;
    v = (v | v << 4) & 0x10C30C30C30C30C3ULL;
    return (v | v << 2) & 0x1249249249249249ULL;
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d g = (poses[i].translation() - box.min()) / 0.01;
    keyed[i] = {spread(static_cast<std::uint64_t>(g.x())) | spread(static_cast<std::uint64_t>(g.y())) << 1 |
                    spread(static_cast<std::uint64_t>(g.z())) << 2,
                i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) order[i] = keyed[i].second;
  return order;
}

// Alg. 2 (Eqs. 27-33) for prototype l.
QueryDensity build_one(const GraspModel& model, int l, const ObjectViewModel& test,
                       const SurfaceLookup& lookup, const PlanParams& params) {
  QueryDensity qd;
  qd.prototype = l;
  const ContactPrototype& proto = model.prototypes[static_cast<size_t>(l)];
  const KernelDensity& M = proto.density;
  const KernelDensity& O = test.density;
  Rng rng = Rng::stream(params.seed, static_cast<std::uint64_t>(l));
  // A fixed random subset of the prototype's surface kernels estimates d_dd.
  std::vector<int> subset;
  const int n_patch = static_cast<int>(proto.patch.size());
  const int m = std::min(n_patch, params.query.divergence_kernels);
  for (int i = 0; i < m; ++i) subset.push_back(static_cast<int>(rng.index(static_cast<std::uint64_t>(n_patch))));

  const int nr = O.descriptor_dim();
  std::vector<float> r(static_cast<size_t>(std::max(nr, 1)));
  std::vector<Pose> drawn;
  drawn.reserve(static_cast<size_t>(params.query.kernels));
  const int max_draws = params.query.kernels * 20;
  for (int draw = 0; draw < max_draws && static_cast<int>(drawn.size()) < params.query.kernels; ++draw) {
    // Alg. 2 line 2: (v, r) ~ O.
    Eigen::Vector3d p_v;
    Eigen::Quaterniond q_v;
    O.sample_from_kernel(O.sample_kernel(rng), rng, &p_v, &q_v, r.data());
    // Line 3: u ~ M_l(u | r).
    std::size_t k;
    if (nr != M.descriptor_dim() ||
        !draw_conditional_kernel(M, r.data(), params.query.rejection_tries, rng, &k)) {
      ++qd.rejected;
      continue;
    }
    Eigen::Vector3d p_u;
    Eigen::Quaterniond q_u;
    M.sample_from_kernel(k, rng, &p_u, &q_u, nullptr);
    // Line 4: s = v o u.
    drawn.push_back(make_pose(p_v, q_v) * make_pose(p_u, q_u));
  }
  // Line 5: the weights. Vanilla: the rejection step already drew (v, r, u)
  // with probability proportional to O(v, r) M(u | r) M(r), so weights are equal.
  std::vector<double> w(drawn.size(), 1.0);
  if (model.variant.new_evaluation) {
    // In the order of the kernels' positions along a space-filling curve, so
    // consecutive ones look up the same part of the test surface (the lookups
    // are what this costs); each weight is the same whatever the order.
    for (std::size_t i : spatial_order(drawn))
      w[i] = std::exp(-params.query.phi * transformed_divergence(proto.patch, subset, drawn[i], lookup));
  }
  qd.density = KernelDensity(0);
  qd.density.reserve(drawn.size());
  for (std::size_t i = 0; i < drawn.size(); ++i)
    qd.density.add(drawn[i].translation(), Eigen::Quaterniond(drawn[i].rotation()), nullptr, w[i]);
  if (!drawn.empty()) {
    KernelBandwidth bw;
    bw.sigma_p = params.query.sigma_p;
    bw.kappa = vmf_kappa_for_rotation_stddev(params.query.rotation_sigma);
    bw.sigma_r = 1.0;
    DensityCutoffs cut;
    cut.position_sigmas = params.query.cutoff_position_sigmas;
    cut.orientation_log = params.query.cutoff_orientation_log;
    qd.density.finalize(bw, cut);
    qd.index = QueryDensityIndex(qd.density);
  }
  return qd;
}

}  // namespace

std::vector<QueryDensity> build_query_densities(const GraspModel& model, const ObjectViewModel& test,
                                                const SurfaceLookup& lookup, const PlanParams& params) {
  const int n = static_cast<int>(model.prototypes.size());
  std::vector<QueryDensity> out(static_cast<size_t>(n));
  parallel::for_each_index(static_cast<std::size_t>(n), parallel::worker_count(params.threads, static_cast<std::size_t>(n)),
                           [&](std::size_t l, std::size_t) { out[l] = build_one(model, static_cast<int>(l), test, lookup, params); });
  return out;
}

}  // namespace gengrasp
