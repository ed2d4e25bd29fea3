#include "core/learning/model_distance.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace gengrasp {

double kernel_distance(const Eigen::Vector3f& p_x, const Eigen::Vector3f& n_x,
                       const Eigen::Vector3f& p_y, const Eigen::Vector3f& n_y,
                       const ModelDistanceParams& params) {
  return params.w_lin * static_cast<double>((p_x - p_y).squaredNorm()) +
         params.w_ang * (1.0 - static_cast<double>(n_x.dot(n_y)));
}

double kernel_to_patch_distance(const Eigen::Vector3f& p_x, const Eigen::Vector3f& n_x,
                                const SurfacePatch& M, const ModelDistanceParams& params) {
  double best = params.cap();
  const double r2 = params.search_radius * params.search_radius;
  const Eigen::Vector3d p = p_x.cast<double>();
  const std::vector<int>& order = M.grid.order();
  M.grid.for_each_range(p, params.search_radius, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t k = b; k < e; ++k) {
      const int j = order[k];
      const double d2 = static_cast<double>((M.p_L[static_cast<size_t>(j)] - p_x).squaredNorm());
      if (d2 > r2) continue;
      const double d = params.w_lin * d2 +
                       params.w_ang * (1.0 - static_cast<double>(M.n_L[static_cast<size_t>(j)].dot(n_x)));
      best = std::min(best, d);
    }
  });
  return best;
}

double patch_divergence(const SurfacePatch& Mi, const SurfacePatch& Mj,
                        const ModelDistanceParams& params) {
  if (Mi.size() == 0) return 0.0;
  double sum = 0.0;
  for (size_t k = 0; k < Mi.size(); ++k)
    sum += kernel_to_patch_distance(Mi.p_L[k], Mi.n_L[k], Mj, params);
  return sum / static_cast<double>(Mi.size());
}

double patch_distance(const SurfacePatch& Mi, const SurfacePatch& Mj,
                      const ModelDistanceParams& params) {
  return std::max(patch_divergence(Mi, Mj, params), patch_divergence(Mj, Mi, params));
}

Eigen::MatrixXd all_pairs_distances(const std::vector<const SurfacePatch*>& models,
                                    const ModelDistanceParams& params) {
  const int n = static_cast<int>(models.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);  // D(i, j) = d_dd(M_i, M_j)
  int threads = params.threads > 0 ? params.threads
                                   : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  // Each row is one task; every entry is computed by exactly one thread, so
  // the result does not depend on the thread count.
  auto work = [&] {
    for (int i = next++; i < n; i = next++)
      for (int j = 0; j < n; ++j)
        if (i != j) D(i, j) = patch_divergence(*models[static_cast<size_t>(i)],
                                               *models[static_cast<size_t>(j)], params);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  Eigen::MatrixXd S(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) S(i, j) = std::max(D(i, j), D(j, i));  // Eq. 22
  return S;
}

}  // namespace gengrasp
