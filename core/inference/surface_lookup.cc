#include "core/inference/surface_lookup.h"

#include <algorithm>
#include <cmath>

#include "core/cloud/spatial_grid.h"

namespace gengrasp {

SurfaceLookup::SurfaceLookup(const SurfaceFeatures& features, const ModelDistanceParams& distance,
                             const SurfaceLookupParams& params)
    : distance_(distance), k_(std::clamp(params.neighbours, 1, 8)) {
  if (features.empty()) return;
  std::vector<Eigen::Vector3f> pos, nrm;
  Eigen::AlignedBox3f box;
  for (const auto& f : features.points) {
    pos.push_back(f.p.cast<float>());
    nrm.push_back(f.normal().cast<float>());
    box.extend(pos.back());
  }
  const float margin = static_cast<float>(params.margin);
  origin_ = box.min() - Eigen::Vector3f::Constant(margin);
  const Eigen::Vector3f size = box.sizes() + Eigen::Vector3f::Constant(2 * margin);
  const float voxel = static_cast<float>(params.voxel);
  inv_voxel_ = 1.0f / voxel;
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::ceil(size[a] * inv_voxel_)));
  const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();
  voxel_.assign(n, -1);

  SpatialGrid grid;
  grid.build(pos, distance.search_radius);
  std::vector<int> found;
  std::vector<std::pair<float, int>> best;
  const double r = distance.search_radius;
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const Eigen::Vector3f c = origin_ + (Eigen::Vector3f(x, y, z) + Eigen::Vector3f::Constant(0.5f)) * voxel;
        grid.radius_search(pos, c.cast<double>(), r, found);
        if (found.empty()) continue;
        best.clear();
        for (int i : found) best.emplace_back((pos[static_cast<std::size_t>(i)] - c).squaredNorm(), i);
        const std::size_t keep = std::min<std::size_t>(best.size(), static_cast<std::size_t>(k_));
        std::partial_sort(best.begin(), best.begin() + static_cast<long>(keep), best.end());
        voxel_[(static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x] = static_cast<std::int32_t>(count_.size());
        count_.push_back(static_cast<std::uint8_t>(keep));
        for (std::size_t j = 0; j < static_cast<std::size_t>(k_); ++j) {
          const int i = best[std::min(j, keep - 1)].second;
          near_.push_back({pos[static_cast<std::size_t>(i)], nrm[static_cast<std::size_t>(i)]});
        }
      }
}

double SurfaceLookup::kernel_distance(const Eigen::Vector3f& p_W, const Eigen::Vector3f& n_W) const {
  const double cap = distance_.cap();
  if (voxel_.empty()) return cap;
  const Eigen::Vector3f g = (p_W - origin_) * inv_voxel_;
  const int x = static_cast<int>(std::floor(g.x())), y = static_cast<int>(std::floor(g.y())),
            z = static_cast<int>(std::floor(g.z()));
  if (x < 0 || y < 0 || z < 0 || x >= dims_.x() || y >= dims_.y() || z >= dims_.z()) return cap;
  const std::int32_t rec = voxel_[(static_cast<std::size_t>(z) * dims_.y() + y) * dims_.x() + x];
  if (rec < 0) return cap;
  const Near* near = near_.data() + static_cast<std::size_t>(rec) * static_cast<std::size_t>(k_);
  const int count = count_[static_cast<std::size_t>(rec)];
  const double r2 = distance_.search_radius * distance_.search_radius;
  double best = cap;
  for (int j = 0; j < count; ++j) {
    const double d2 = static_cast<double>((near[j].p - p_W).squaredNorm());
    if (d2 > r2) continue;
    best = std::min(best, distance_.w_lin * d2 + distance_.w_ang * (1.0 - static_cast<double>(near[j].n.dot(n_W))));
  }
  return best;
}

}  // namespace gengrasp
