#include "core/inference/query_density.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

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
bool draw_conditional_kernel(const KernelDensity& M, const float* r, int tries, Rng& rng, std::size_t* k) {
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
  qd.density = KernelDensity(0);
  qd.density.reserve(static_cast<size_t>(params.query.kernels));
  const int max_draws = params.query.kernels * 20;
  int accepted = 0;
  for (int draw = 0; draw < max_draws && accepted < params.query.kernels; ++draw) {
    // Alg. 2 line 2: (v, r) ~ O.
    Eigen::Vector3d p_v;
    Eigen::Quaterniond q_v;
    O.sample(rng, &p_v, &q_v, r.data());
    // Line 3: u ~ M_l(u | r).
    std::size_t k;
    if (nr != M.descriptor_dim() || !draw_conditional_kernel(M, r.data(), params.query.rejection_tries, rng, &k)) {
      ++qd.rejected;
      continue;
    }
    Eigen::Vector3d p_u;
    Eigen::Quaterniond q_u;
    M.sample_from_kernel(k, rng, &p_u, &q_u, nullptr);
    // Line 4: s = v o u.
    const Pose X_WL = make_pose(p_v, q_v) * make_pose(p_u, q_u);
    // Line 5: the weight. Vanilla: the rejection step already drew (v, r, u)
    // with probability proportional to O(v, r) M(u | r) M(r), so weights are equal.
    double w = 1.0;
    if (model.variant.new_evaluation)
      w = std::exp(-params.query.phi * transformed_divergence(proto.patch, subset, X_WL, lookup));
    qd.density.add(X_WL.translation(), Eigen::Quaterniond(X_WL.rotation()), nullptr, w);
    ++accepted;
  }
  if (accepted > 0) {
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
  int threads = params.threads > 0 ? params.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  auto work = [&] {
    for (int l = next++; l < n; l = next++) out[static_cast<size_t>(l)] = build_one(model, l, test, lookup, params);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace gengrasp
