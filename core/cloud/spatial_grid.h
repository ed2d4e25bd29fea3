// A hashed uniform grid over 3-D points for fixed-radius neighbour queries.
//
// Build once (sort by cell), then query without allocating: for_each_range
// visits the contiguous ranges of order() whose cells meet the cube
// [p - r, p + r]; the caller checks exact distances. With the cell edge equal
// to the query radius a query visits at most 27 cells. Cells are hashed, so
// far outliers cost nothing; cell coordinates are clamped to +-2^20 cells,
// which keeps every answer a superset of the true neighbours.
// Immutable after build, hence safe to query from many threads.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace gengrasp {

class SpatialGrid {
 public:
  // Indexes the finite positions; `cell` is the cell edge (> 0, metres).
  void build(const std::vector<Eigen::Vector3d>& positions, double cell);
  void build(const std::vector<Eigen::Vector3f>& positions, double cell);

  double cell_size() const { return cell_; }
  bool empty() const { return order_.empty(); }
  std::size_t cell_count() const { return cells_; }  // occupied cells
  // Indices of the indexed positions, grouped by cell.
  const std::vector<int>& order() const { return order_; }

  // Calls f(begin, end) for each range [begin, end) of order() whose cell
  // meets the axis-aligned cube of half-edge r around p.
  template <class F>
  void for_each_range(const Eigen::Vector3d& p, double r, F&& f) const {
    if (order_.empty()) return;
    const std::int64_t x0 = coord(p.x() - r), x1 = coord(p.x() + r);
    const std::int64_t y0 = coord(p.y() - r), y1 = coord(p.y() + r);
    const std::int64_t z0 = coord(p.z() - r), z1 = coord(p.z() + r);
    for (std::int64_t z = z0; z <= z1; ++z)
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) {
          const Slot* s = find(pack(x, y, z));
          if (s) f(s->begin, s->end);
        }
  }

  // Indices (into the built positions) of the points within r of p, appended
  // to `out` after clearing it. Allocates only when `out` must grow.
  template <class Vec3>
  void radius_search(const std::vector<Vec3>& positions, const Eigen::Vector3d& p, double r,
                     std::vector<int>& out) const {
    out.clear();
    using Scalar = typename Vec3::Scalar;
    const Scalar r2 = static_cast<Scalar>(r * r);
    const Vec3 c = p.template cast<Scalar>();
    for_each_range(p, r, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        const int i = order_[k];
        if ((positions[i] - c).squaredNorm() <= r2) out.push_back(i);
      }
    });
  }

 private:
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t begin = 0, end = 0;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static constexpr std::int64_t kLimit = std::int64_t(1) << 20;

  std::int64_t coord(double v) const {
    const double c = std::floor(v * inv_cell_);
    if (!(c > -double(kLimit))) return -kLimit;  // also catches NaN
    if (c > double(kLimit - 1)) return kLimit - 1;
    return static_cast<std::int64_t>(c);
  }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return (std::uint64_t(x + kLimit) << 42) | (std::uint64_t(y + kLimit) << 21) |
           std::uint64_t(z + kLimit);
  }
  std::uint64_t slot_of(std::uint64_t key) const {
    return ((key * 0x9E3779B97F4A7C15ULL) >> 32) & mask_;
  }
  const Slot* find(std::uint64_t key) const {
    for (std::uint64_t i = slot_of(key);; i = (i + 1) & mask_) {
      const Slot& s = table_[i];
      if (s.key == key) return &s;
      if (s.key == kEmpty) return nullptr;
    }
  }
  template <class Vec3>
  void build_impl(const std::vector<Vec3>& positions, double cell);

  double cell_ = 1.0, inv_cell_ = 1.0;
  std::uint64_t mask_ = 0;
  std::size_t cells_ = 0;
  std::vector<Slot> table_;
  std::vector<int> order_;
};

}  // namespace gengrasp
