#include "core/common/parallel.h"
#include "core/learning/model_distance.h"

#include <emmintrin.h>

#include <algorithm>
#include <limits>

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
  // No point of M within the search radius: the box test saves the grid lookups.
  if (M.box.exteriorDistance(p_x) > static_cast<float>(params.search_radius)) return best;
  const float r2 = static_cast<float>(params.search_radius * params.search_radius);
  const float w_lin = static_cast<float>(params.w_lin), w_ang = static_cast<float>(params.w_ang);
  const float px = p_x.x(), py = p_x.y(), pz = p_x.z(), nx = n_x.x(), ny = n_x.y(), nz = n_x.z();
  const float* gx = M.gx.data();
  const float* gy = M.gy.data();
  const float* gz = M.gz.data();
  const float* gnx = M.gnx.data();
  const float* gny = M.gny.data();
  const float* gnz = M.gnz.data();
  // Contiguous runs, four kernels at a time (SSE), the rest one by one.
  const __m128 vpx = _mm_set1_ps(px), vpy = _mm_set1_ps(py), vpz = _mm_set1_ps(pz);
  const __m128 vnx = _mm_set1_ps(nx), vny = _mm_set1_ps(ny), vnz = _mm_set1_ps(nz);
  const __m128 vr2 = _mm_set1_ps(r2), vwl = _mm_set1_ps(w_lin), vwa = _mm_set1_ps(w_ang), one = _mm_set1_ps(1.0f);
  const __m128 none = _mm_set1_ps(std::numeric_limits<float>::infinity());
  __m128 vm = _mm_set1_ps(static_cast<float>(best));
  float best_f = static_cast<float>(best);
  M.grid.for_each_range(p_x.cast<double>(), params.search_radius, [&](std::uint32_t b, std::uint32_t e) {
    std::uint32_t k = b;
    for (; k + 4 <= e; k += 4) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(gx + k), vpx);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(gy + k), vpy);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(gz + k), vpz);
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_loadu_ps(gnx + k), vnx), _mm_mul_ps(_mm_loadu_ps(gny + k), vny)),
                                    _mm_mul_ps(_mm_loadu_ps(gnz + k), vnz));
      const __m128 d = _mm_add_ps(_mm_mul_ps(vwl, d2), _mm_mul_ps(vwa, _mm_sub_ps(one, dot)));
      const __m128 within = _mm_cmple_ps(d2, vr2);
      vm = _mm_min_ps(vm, _mm_or_ps(_mm_and_ps(within, d), _mm_andnot_ps(within, none)));
    }
    for (; k < e; ++k) {
      const float dx = gx[k] - px, dy = gy[k] - py, dz = gz[k] - pz;
      const float d2 = dx * dx + dy * dy + dz * dz;
      const float d = w_lin * d2 + w_ang * (1.0f - (gnx[k] * nx + gny[k] * ny + gnz[k] * nz));
      if (d2 <= r2 && d < best_f) best_f = d;
    }
  });
  alignas(16) float lanes[4];
  _mm_store_ps(lanes, vm);
  for (float v : lanes) best_f = std::min(best_f, v);
  return std::min(best, static_cast<double>(best_f));
}

double patch_divergence(const SurfacePatch& Mi, const SurfacePatch& Mj,
                        const ModelDistanceParams& params) {
  if (Mi.size() == 0) return 0.0;
  // Boxes farther apart than the search radius: every kernel scores the cap.
  if (Mj.size() == 0 || Mi.box.exteriorDistance(Mj.box) > static_cast<float>(params.search_radius)) return params.cap();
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
  // Each row is one task; every entry is computed by exactly one thread, so
  // the result does not depend on the thread count.
  parallel::for_each_index(static_cast<std::size_t>(n), parallel::worker_count(params.threads, static_cast<std::size_t>(n)),
                           [&](std::size_t row, std::size_t) {
                             const int i = static_cast<int>(row);
                             for (int j = 0; j < n; ++j)
                               if (i != j) D(i, j) = patch_divergence(*models[row], *models[static_cast<size_t>(j)], params);
                           });
  Eigen::MatrixXd S(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) S(i, j) = std::max(D(i, j), D(j, i));  // Eq. 22
  return S;
}

}  // namespace gengrasp
