// A fast evaluator of a query density (Eq. 33, Kopicki 2019) over link poses,
// for the annealing loop, which asks it over a million times per plan.
//
// The density is the finalised KernelDensity of a QueryDensity (poses only,
// Nr = 0): log Q(p, q) = log sum_j w_j N_3(p | p_j, sigma_p) Theta(q | q_j, kappa),
// over the kernels within its cut-offs (|p - p_j| <= position_sigmas sigma_p
// and kappa (1 - |q . q_j|) <= orientation_log), exactly the terms
// KernelDensity::log_pdf_pose sums. Only the data layout and the order of
// the work differ:
//
//   - a grid over the kernels' bounding box (cells r / 1.3 in y and z,
//     eight times finer in x, r the position cut-off), kernels sorted by cell
//     (z, y, x): each grid row clipped to the sphere of radius r about p is
//     one contiguous run of kernels, and rows beyond r are never touched;
//     each row keeps the starts of its occupied cells only, so the table of
//     a density is a few kilobytes and stays in cache;
//   - a first, branch-free pass over those runs on compact copies of the
//     kernels (16-bit fixed-point positions and quaternions, four kernels in
//     one 64-byte cache line, tested four at a time with SSE2 integer
//     arithmetic) keeps the kernels that may pass both cut-offs, with margins
//     that cover the rounding; a second pass tests the survivors exactly, in
//     double, and sums their terms (about one kernel in ten reaches it);
//   - the sum is scaled by its peak factor, one log at the end.
//
// Memory traffic, not arithmetic, limits this evaluation (a chain's links
// each touch their own density), hence the compact first-pass copies.
// The kernels summed are exactly those KernelDensity sums, in another order:
// values agree with it to rounding (about 1e-14 relative). Immutable after
// construction; evaluation is const, allocates nothing and is thread-safe.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/density/kernel_density.h"

namespace gengrasp {

// Counts of evaluations, for benchmarks and tuning (summed over the calls given it).
struct QueryIndexStats {
  long rows = 0;        // grid rows visited
  long visited = 0;     // kernels tested by the first (fixed-point) pass
  long candidates = 0;  // ... that passed it
  long summed = 0;      // ... and passed the exact test
};

class QueryDensityIndex {
 public:
  QueryDensityIndex() = default;
  // Indexes a finalised pose-only density (descriptor_dim() == 0); throws
  // std::invalid_argument otherwise. `max_cells` bounds the grid's memory
  // (4 bytes a cell): the cell edge grows when the box would need more.
  explicit QueryDensityIndex(const KernelDensity& density, std::size_t max_cells = std::size_t(1) << 20);

  bool empty() const { return n_ == 0; }
  std::size_t size() const { return n_; }
  double cell_size() const { return cell_; }  // in y and z (x: an eighth of it)
  std::size_t memory_bytes() const;  // grid and kernels

  // log Q(p, q) (Eq. 33 kernels, Eq. 4 without the descriptor factor); -inf
  // when no kernel is within the cut-offs. q need not be normalised.
  double log_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
    return evaluate<false>(p, q, nullptr);
  }
  // The same for a link pose given by its rotation matrix.
  double log_pdf(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) const {
    return evaluate<false>(p, Eigen::Quaterniond(R), nullptr);
  }
  // The same, adding what the evaluation visited to *stats.
  double log_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, QueryIndexStats* stats) const;

  // An upper bound on log_pdf(p, q) for every q and every p in the bound
  // grid's cell holding p: the log of the summed weights of the kernels that
  // can be within the position cut-off of that cell, times the peak factor
  // (each kernel's factors are at most 1). -inf where no kernel is within reach.
  double log_pdf_bound(const Eigen::Vector3d& p) const;
  double max_log_pdf_bound() const { return max_bound_; }

  // One cache line of four kernels for the first pass, in fixed point:
  // positions in units of unit_ from fixed_origin_ (0 .. 16383), quaternion
  // components times 32767.
  struct alignas(64) Block {
    std::int16_t xy[8];  // x0 y0 x1 y1 x2 y2 x3 y3
    std::int16_t z[8];   // z0 0 z1 0 z2 0 z3 0
    std::int16_t q[16];  // w x y z of kernels 0, 1, 2, 3
  };

 private:
  struct alignas(64) Exact {  // one cache line: position relative to origin_, quaternion, weight
    double x, y, z, qw, qx, qy, qz, w;
  };
  void build_bound_grid(std::size_t max_cells);
  template <bool kStats>
  double evaluate(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, QueryIndexStats* stats) const;

  // Grid: origin (min corner of the kernels' box), cell edge, dimensions. Row
  // (z, y) holds cells x = 0 .. nx-1 but stores only its occupied ones,
  // xlo .. xhi (the kernels lie near a surface, so most of the box is empty,
  // and a dense table would not stay in cache): its kernels start at a
  // multiple of 4 (the rows are padded), cell x's at start_[off + x - xlo],
  // and start_[off + xhi + 1 - xlo] ends the row.
  struct Row {
    std::uint32_t off = 0;  // into start_
    std::int32_t xlo = 1, xhi = 0;  // occupied cells (none: xlo > xhi)
  };
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero(), box_max_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0, inv_cell_ = 1.0;  // cell edge in y and z
  double inv_cell_x_ = 1.0;              // 1 / cell edge in x
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<Row> rows_;             // (z ny + y)
  std::vector<std::uint32_t> start_;
  // Kernels in padded cell order (padding never read): exact copies and
  // the first pass's blocks (kernels 4b .. 4b+3 in block b).
  std::size_t n_ = 0;
  std::vector<Exact> kernels_;
  std::vector<Block> blocks_;
  Eigen::Vector3d fixed_origin_ = Eigen::Vector3d::Zero();
  double unit_ = 1.0, inv_unit_ = 1.0;
  std::int32_t r2_fixed_ = 0;  // first pass keeps D^2 <= this (positions in units)
  std::int32_t q_fixed_ = 0;   // ... and |q . q_j| 32767^2 >= this
  // Constants of the density.
  double r_ = 0, r2_ = 0;          // position cut-off and its square
  double inv_2sp2_ = 0;            // 1 / (2 sigma_p^2)
  double kappa_ = 0, cut_q_ = -1;  // concentration; least |q . q_j| kept
  bool antipodal_flat_ = true;     // (1 + e^{-2 kappa t}) / 2 == 1/2 for every kept t
  double log_scale_ = 0;           // log of the common peak factor (normalisers)
  // Bound grid: cubic cells of edge r over the box grown by r; per cell the
  // log bound of log_pdf_bound.
  Eigen::Vector3d bound_origin_ = Eigen::Vector3d::Zero();
  double inv_bound_cell_ = 1.0;
  int bx_ = 0, by_ = 0, bz_ = 0;
  std::vector<float> bound_;
  double max_bound_ = -std::numeric_limits<double>::infinity();
};

}  // namespace gengrasp
