#include "core/cloud/spatial_grid.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace gengrasp {

template <class Vec3>
void SpatialGrid::build_impl(const std::vector<Vec3>& positions, double cell) {
  if (!(cell > 0) || !std::isfinite(cell)) throw std::invalid_argument("SpatialGrid: bad cell size");
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector3d p = positions[i].template cast<double>();
    if (!p.allFinite()) continue;
    keyed.emplace_back(pack(coord(p.x()), coord(p.y()), coord(p.z())), static_cast<int>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  order_.resize(keyed.size());
  std::size_t cells = 0;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    order_[k] = keyed[k].second;
    if (k == 0 || keyed[k].first != keyed[k - 1].first) ++cells;
  }
  cells_ = cells;
  std::size_t capacity = 16;
  while (capacity < 2 * cells) capacity *= 2;
  table_.assign(capacity, Slot{});
  mask_ = capacity - 1;
  for (std::size_t k = 0; k < keyed.size();) {
    std::size_t e = k;
    while (e < keyed.size() && keyed[e].first == keyed[k].first) ++e;
    std::uint64_t i = slot_of(keyed[k].first);
    while (table_[i].key != kEmpty) i = (i + 1) & mask_;
    table_[i] = Slot{keyed[k].first, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(e)};
    k = e;
  }
}

void SpatialGrid::build(const std::vector<Eigen::Vector3d>& positions, double cell) {
  build_impl(positions, cell);
}
void SpatialGrid::build(const std::vector<Eigen::Vector3f>& positions, double cell) {
  build_impl(positions, cell);
}

}  // namespace gengrasp
