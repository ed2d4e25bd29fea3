#include "core/inference/query_index.h"

#include "core/common/check.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif


#include "core/density/vmf.h"

namespace gengrasp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFinerX = 8.0;  // grid cells are this many times finer in x than in y and z

// 2^(j / 32), j = 0..31.
const std::array<double, 32> kExp2Fraction = [] {
  std::array<double, 32> t{};
  for (int j = 0; j < 32; ++j) t[static_cast<std::size_t>(j)] = std::exp2(j / 32.0);
  return t;
}();

// e^x for x <= 0 (0 below -708), within a few ulp of std::exp: x = (k / 32)
// ln 2 + r with |r| <= ln 2 / 64, e^x = 2^(k >> 5) 2^((k & 31) / 32) e^r, e^r
// by its Taylor polynomial of degree 6 (truncation below 2e-18). Inline and
// branch-light, for the few dozen kernel terms of each evaluation.
inline double exp_nonpositive(double x) {
  if (!(x >= -708.0)) return 0.0;
  constexpr double kShift = 0x1.8p52;                    // rounds to an integer when added
  constexpr double kInvStep = 46.166241308446828384;     // 32 / ln 2
  constexpr double kStepHi = 6.93147180369123816490e-01 / 32;  // ln 2 / 32 in two parts (fdlibm's),
  constexpr double kStepLo = 1.90821492927058770002e-10 / 32;  // k kStepHi exact for |k| < 2^21
  const double kd = (x * kInvStep + kShift) - kShift;
  const std::int64_t k = static_cast<std::int64_t>(kd);
  const double r = (x - kd * kStepHi) - kd * kStepLo;
  const double p =
      1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720))))));
  const std::uint64_t bits = static_cast<std::uint64_t>((k >> 5) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return scale * (kExp2Fraction[static_cast<std::size_t>(k & 31)] * p);
}

// Distance from v to the interval [lo, lo + cell] (0 inside).
inline double gap(double v, double lo, double cell) {
  if (v < lo) return lo - v;
  if (v > lo + cell) return v - lo - cell;
  return 0.0;
}

}  // namespace

// Eq. 33's kernels (Eq. 4 on poses) laid out for evaluation; the constants are
// KernelDensity's (Eqs. 4-5).
QueryDensityIndex::QueryDensityIndex(const KernelDensity& d, std::size_t max_cells) {
  if (!d.finalized() || d.descriptor_dim() != 0)
    throw std::invalid_argument("QueryDensityIndex: needs a finalised density over poses only");
  const KernelBandwidth& bw = d.bandwidth();
  const DensityCutoffs& cut = d.cutoffs();
  r_ = cut.position_sigmas * bw.sigma_p;
  r2_ = r_ * r_;
  inv_2sp2_ = 1.0 / (2 * bw.sigma_p * bw.sigma_p);
  kappa_ = bw.kappa;
  cut_q_ = kappa_ > 0 ? 1.0 - cut.orientation_log / kappa_ : -1.0;
  // The antipodal factor (1 + e^{-2 kappa t}) / 2 is taken as 1/2 once 2 kappa t >= 40
  // (as KernelDensity does); when every kept t is that large, fold it into the weights.
  antipodal_flat_ = cut_q_ > 0 && 2 * kappa_ * cut_q_ >= 40.0;
  log_scale_ = -1.5 * std::log(2 * kPi * bw.sigma_p * bw.sigma_p) + vmf_log_normaliser(kappa_) + kappa_;

  n_ = d.size();
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < n_; ++i) box.extend(d.position(i));
  origin_ = box.min();
  box_max_ = box.max();
  const Eigen::Vector3d extent = box.sizes();
  // Cells r / 1.3 in y and z (a query's rows then span at most 4 cells each
  // way) and 8 times finer in x, to clip the rows closely to the sphere: the
  // balance of rows visited against kernels tested that measured fastest.
  cell_ = r_ / 1.3;
  auto dims_for = [&](double c) {
    nx_ = static_cast<int>(std::floor(extent.x() * kFinerX / c)) + 1;
    ny_ = static_cast<int>(std::floor(extent.y() / c)) + 1;
    nz_ = static_cast<int>(std::floor(extent.z() / c)) + 1;
    return static_cast<std::size_t>(nx_ + 1) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_);
  };
  while (dims_for(cell_) > std::max<std::size_t>(max_cells, 1)) cell_ *= 1.25;
  inv_cell_ = 1.0 / cell_;
  inv_cell_x_ = kFinerX / cell_;
  // Fixed point: every query that can have a kernel within r lies in the box
  // grown by r, mapped to 0 .. 16000; rounding moves a kernel and the query by
  // at most half a unit per axis each, so a true distance <= r is at most
  // r / unit + sqrt(3) in fixed point. Quaternions: |q.q' S^2 - dot| <= 2 S + 1.
  fixed_origin_ = origin_ - Eigen::Vector3d::Constant(r_);
  unit_ = (extent.maxCoeff() + 2 * r_) / 16000.0;
  inv_unit_ = 1.0 / unit_;
  r2_fixed_ = static_cast<std::int32_t>(std::floor(std::pow(r_ * inv_unit_ + 2.0, 2)));
  constexpr double S = 32767.0;
  q_fixed_ = static_cast<std::int32_t>(std::max(-1.0, std::floor(S * S * cut_q_ - 2 * S - 2)));

  auto clamp_cell = [](double v, int n_axis) { return std::clamp(static_cast<int>(std::floor(v)), 0, n_axis - 1); };
  std::vector<std::uint32_t> cell_of(n_);  // (z ny + y)(nx + 1) + x
  for (std::size_t i = 0; i < n_; ++i) {
    const Eigen::Vector3d g = (d.position(i) - origin_) * inv_cell_;
    cell_of[i] = static_cast<std::uint32_t>((clamp_cell(g.z(), nz_) * ny_ + clamp_cell(g.y(), ny_)) * (nx_ + 1) +
                                            clamp_cell(g.x() * kFinerX, nx_));
  }
  std::vector<std::uint32_t> order(n_);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return cell_of[a] < cell_of[b]; });
  // Padded positions: each row starts at a multiple of 4.
  const std::size_t row_cells = static_cast<std::size_t>(nx_ + 1);
  std::vector<std::uint32_t> count(row_cells * ny_ * nz_, 0);
  for (std::size_t i = 0; i < n_; ++i) ++count[cell_of[i]];
  // Dense starts first (construction only), then each row's occupied span.
  std::vector<std::uint32_t> dense(count.size(), 0);
  rows_.assign(static_cast<std::size_t>(ny_) * nz_, Row{});
  start_.clear();
  std::uint32_t at = 0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const std::size_t row = r * row_cells;
    at = (at + 3) & ~3u;
    for (int x = 0; x <= nx_; ++x) dense[row + x] = at, at += count[row + x];
    int xlo = 0, xhi = nx_ - 1;
    while (xlo < nx_ && count[row + xlo] == 0) ++xlo;
    while (xhi >= xlo && count[row + xhi] == 0) --xhi;
    if (xlo > xhi) continue;  // empty row: Row{} has xlo > xhi
    Row& R = rows_[r];
    R.xlo = xlo, R.xhi = xhi;
    R.off = static_cast<std::uint32_t>(start_.size());
    for (int x = R.xlo; x <= R.xhi + 1; ++x) start_.push_back(dense[row + x]);
  }
  start_.shrink_to_fit();
  const std::size_t padded = (at + 3) & ~3u;
  kernels_.assign(padded, Exact{INFINITY, INFINITY, INFINITY, 0, 0, 0, 0, 0});
  blocks_.assign(padded / 4, Block{});
  std::vector<std::uint32_t> next(std::move(dense));
  auto fix = [&](double v, double o) {
    return static_cast<std::int16_t>(std::clamp(std::lround((v - o) * inv_unit_), 0L, 16383L));
  };
  for (std::size_t i : order) {
    const std::uint32_t k = next[cell_of[i]]++;
    const Eigen::Vector3d p = d.position(i) - origin_;
    const Eigen::Quaterniond& q = d.orientation(i);
    kernels_[k] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), antipodal_flat_ ? 0.5 * d.weight(i) : d.weight(i)};
    Block& B = blocks_[k / 4];
    const int l = static_cast<int>(k % 4);
    const Eigen::Vector3d& pw = d.position(i);
    B.xy[2 * l] = fix(pw.x(), fixed_origin_.x());
    B.xy[2 * l + 1] = fix(pw.y(), fixed_origin_.y());
    B.z[2 * l] = fix(pw.z(), fixed_origin_.z());
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int a = 0; a < 4; ++a) B.q[4 * l + a] = static_cast<std::int16_t>(std::lround(c[a] * S));
  }
  if (n_ > 0) build_bound_grid(max_cells);
}

// The bound grid of log_pdf_bound: cells of edge r / 2; a cell's bound sums,
// over the kernels within r of the cell, the weight times the position factor
// at the cell's nearest point, exp(-dist^2 / (2 sigma_p^2)): no query in the
// cell is nearer to a kernel, and the orientation factors are at most 1.
void QueryDensityIndex::build_bound_grid(std::size_t max_cells) {
  double cell = r_ / 2;
  const Eigen::Vector3d extent = box_max_ - origin_ + Eigen::Vector3d::Constant(2 * r_);
  auto dims_for = [&](double c) {
    bx_ = static_cast<int>(std::floor(extent.x() / c)) + 1;
    by_ = static_cast<int>(std::floor(extent.y() / c)) + 1;
    bz_ = static_cast<int>(std::floor(extent.z() / c)) + 1;
    return static_cast<std::size_t>(bx_) * by_ * bz_;
  };
  while (dims_for(cell) > std::max<std::size_t>(max_cells, 1)) cell *= 1.25;
  bound_origin_ = origin_ - Eigen::Vector3d::Constant(r_);
  inv_bound_cell_ = 1.0 / cell;
  const int dims[3] = {bx_, by_, bz_};
  std::vector<double> sum(static_cast<std::size_t>(bx_) * by_ * bz_, 0.0);
  // Per axis, the cells within r of the kernel: first index, gaps^2 and factors.
  constexpr int kMaxSpan = 64;
  int first[3], span[3];
  double gap2[3][kMaxSpan], factor[3][kMaxSpan];
  for (std::size_t k = 0; k < kernels_.size(); ++k) {
    const Exact& K = kernels_[k];
    if (!(K.w > 0)) continue;  // padding
    const double v[3] = {K.x + r_, K.y + r_, K.z + r_};  // in the bound grid's frame
    for (int a = 0; a < 3; ++a) {
      const int lo = std::max(0, static_cast<int>(std::floor((v[a] - r_) * inv_bound_cell_)));
      const int hi = std::min(dims[a] - 1, static_cast<int>(std::floor((v[a] + r_) * inv_bound_cell_)));
      first[a] = lo;
      span[a] = std::min(kMaxSpan, hi - lo + 1);
      for (int i = 0; i < span[a]; ++i) {
        const double g = gap(v[a], (lo + i) * cell, cell);
        gap2[a][i] = g * g;
        factor[a][i] = std::exp(-g * g * inv_2sp2_);
      }
    }
    for (int z = 0; z < span[2]; ++z)
      for (int y = 0; y < span[1]; ++y) {
        const double gyz = gap2[2][z] + gap2[1][y];
        if (gyz > r2_) continue;
        const double wyz = K.w * factor[2][z] * factor[1][y];
        double* row = sum.data() + (static_cast<std::size_t>(first[2] + z) * by_ + (first[1] + y)) * bx_ + first[0];
        for (int x = 0; x < span[0]; ++x)
          if (gyz + gap2[0][x] <= r2_) row[x] += wyz * factor[0][x];
      }
  }
  // Rounded up: the bound must hold for log_pdf as computed, so a small margin
  // covers the different order of the sums and the float.
  bound_.assign(sum.size(), -std::numeric_limits<float>::infinity());
  max_bound_ = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (sum[i] > 0) {
      const double b = std::log(sum[i] * (1 + 1e-9)) + log_scale_ + 1e-5;
      bound_[i] = std::nextafter(static_cast<float>(b), std::numeric_limits<float>::infinity());
      max_bound_ = std::max(max_bound_, static_cast<double>(bound_[i]));
    }
}

double QueryDensityIndex::log_pdf_bound(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d g = (p - bound_origin_) * inv_bound_cell_;
  if (!(g.minCoeff() >= 0.0) || g.x() >= bx_ || g.y() >= by_ || g.z() >= bz_)
    return -std::numeric_limits<double>::infinity();
  return bound_[(static_cast<std::size_t>(g.z()) * by_ + static_cast<std::size_t>(g.y())) * bx_ +
                static_cast<std::size_t>(g.x())];
}

std::size_t QueryDensityIndex::memory_bytes() const {
  return bound_.size() * sizeof(float) + rows_.size() * sizeof(Row) + start_.size() * sizeof(std::uint32_t) + kernels_.size() * sizeof(Exact) + blocks_.size() * sizeof(Block);
}

double QueryDensityIndex::log_pdf(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                  QueryIndexStats* stats) const {
  return stats ? evaluate<true>(p, q, stats) : evaluate<false>(p, q, nullptr);
}

namespace {

// Rounds v to the nearest integer, halves away from zero (|v| < 2^30).
inline std::int32_t round_int(double v) { return static_cast<std::int32_t>(v + (v >= 0 ? 0.5 : -0.5)); }

// The first pass's query in fixed point (see the constructor).
struct FixedQuery {
  std::int16_t xy[8], z[8], q[8];
  std::int32_t r2, cq;
#if defined(__SSE2__)
  __m128i vxy, vz, vq, vr2, vcq, vncq;
  void broadcast() {
    vxy = _mm_loadu_si128(reinterpret_cast<const __m128i*>(xy));
    vz = _mm_loadu_si128(reinterpret_cast<const __m128i*>(z));
    vq = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
    vr2 = _mm_set1_epi32(r2 + 1);
    vcq = _mm_set1_epi32(cq - 1);
    vncq = _mm_set1_epi32(1 - cq);
  }
#else
  void broadcast() {}
#endif
};

constexpr int kLaneMask[5] = {0, 1, 3, 7, 15};

#if defined(__SSE2__)
// For each 4-bit lane mask: the lanes set, in order, and how many.
struct Compaction {
  alignas(16) std::int32_t lane[16][4];
  int count[16];
};
const Compaction kCompaction = [] {
  Compaction c{};
  for (int m = 0; m < 16; ++m) {
    int n = 0;
    for (int l = 0; l < 4; ++l)
      if (m >> l & 1) c.lane[m][n++] = l;
    c.count[m] = n;
  }
  return c;
}();
#endif

// Appends to cand the kernel indices in [b, e) whose fixed-point copies pass
// both loose cut-offs, |p_j - p|^2 <= r2 and |q_j . q| >= cq, four (one block)
// at a time, without branches on the data.
inline int first_pass(const QueryDensityIndex::Block* blocks, std::uint32_t b, std::uint32_t e, const FixedQuery& Q,
                      std::uint32_t* cand, int n) {
#if defined(__SSE2__)
  const __m128i* B = reinterpret_cast<const __m128i*>(blocks + b / 4);
  int first = 15 & ~kLaneMask[b & 3];  // lanes of the first block before b are not in the run
  for (std::uint32_t j = b & ~3u; j < e; j += 4, B += 4) {
    const __m128i dxy = _mm_subs_epi16(_mm_load_si128(B), Q.vxy);
    const __m128i dz = _mm_subs_epi16(_mm_load_si128(B + 1), Q.vz);
    const __m128i d2 = _mm_add_epi32(_mm_madd_epi16(dxy, dxy), _mm_madd_epi16(dz, dz));
    const __m128i h01 = _mm_madd_epi16(_mm_load_si128(B + 2), Q.vq);  // per kernel: wx part, yz part
    const __m128i h23 = _mm_madd_epi16(_mm_load_si128(B + 3), Q.vq);
    const __m128 a = _mm_castsi128_ps(h01), c = _mm_castsi128_ps(h23);
    const __m128i t = _mm_add_epi32(_mm_castps_si128(_mm_shuffle_ps(a, c, _MM_SHUFFLE(2, 0, 2, 0))),
                                    _mm_castps_si128(_mm_shuffle_ps(a, c, _MM_SHUFFLE(3, 1, 3, 1))));
    const __m128i keep =
        _mm_and_si128(_mm_cmpgt_epi32(Q.vr2, d2), _mm_or_si128(_mm_cmpgt_epi32(t, Q.vcq), _mm_cmplt_epi32(t, Q.vncq)));
    const int m = _mm_movemask_ps(_mm_castsi128_ps(keep)) & first & kLaneMask[std::min<std::uint32_t>(e - j, 4)];
    first = 15;
    // Survivors appended without a branch: always store four, count the kept.
    const __m128i idx = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(j)),
                                      _mm_load_si128(reinterpret_cast<const __m128i*>(kCompaction.lane[m])));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cand + n), idx);
    n += kCompaction.count[m];
  }
#else
  for (std::uint32_t j = b; j < e; ++j) {
    const QueryDensityIndex::Block& B = blocks[j / 4];
    const int l = static_cast<int>(j % 4);
    const std::int32_t dx = B.xy[2 * l] - Q.xy[0], dy = B.xy[2 * l + 1] - Q.xy[1], dz = B.z[2 * l] - Q.z[0];
    std::int32_t t = 0;
    for (int a = 0; a < 4; ++a) t += std::int32_t(B.q[4 * l + a]) * Q.q[a];
    cand[n] = j;
    n += (dx * dx + dy * dy + dz * dz <= Q.r2) & (std::abs(t) >= Q.cq);
  }
#endif
  return n;
}

}  // namespace

// Eq. 33 (Kopicki 2019) with Eq. 4's pose factors: sum over the kernels within
// the cut-offs of w_j exp(-|p - p_j|^2 / (2 sigma_p^2) + kappa (|q . q_j| - 1))
// times the antipodal factor of Eq. 5, in log.
template <bool kStats>
double QueryDensityIndex::evaluate(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_in,
                                   QueryIndexStats* stats) const {
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  if (n_ == 0 || !p_W.allFinite()) return kNegInf;
  // No kernel within r when p is further than r outside the kernels' box.
  if ((p_W.array() < origin_.array() - r_).any() || (p_W.array() > box_max_.array() + r_).any()) return kNegInf;
  const Eigen::Quaterniond q = q_in.normalized();
  const Eigen::Vector3d p = p_W - origin_;
  FixedQuery fq{};
  {
    const Eigen::Vector3d f = (p_W - fixed_origin_) * inv_unit_;
    auto fix = [](double v) { return static_cast<std::int16_t>(std::clamp(round_int(v), 0, 16383)); };
    const std::int16_t x = fix(f.x()), y = fix(f.y()), z = fix(f.z());
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int l = 0; l < 4; ++l) fq.xy[2 * l] = x, fq.xy[2 * l + 1] = y, fq.z[2 * l] = z, fq.z[2 * l + 1] = 0;
    for (int a = 0; a < 4; ++a) fq.q[a] = fq.q[a + 4] = static_cast<std::int16_t>(round_int(c[a] * 32767.0));
    fq.r2 = r2_fixed_;
    fq.cq = q_fixed_;
    fq.broadcast();
  }
  // Cell coordinates are > -2 (-2 kFinerX in x) here: truncation after a shift is floor.
  auto cell_floor = [&](double v) { return static_cast<int>(v * inv_cell_ + 8.0) - 8; };
  auto cell_floor_x = [&](double v) { return static_cast<int>(v * inv_cell_x_ + 64.0) - 64; };
  const int z0 = std::max(0, cell_floor(p.z() - r_)), z1 = std::min(nz_ - 1, cell_floor(p.z() + r_));
  const int y0 = std::max(0, cell_floor(p.y() - r_)), y1 = std::min(ny_ - 1, cell_floor(p.y() + r_));
  constexpr int kBuf = 256;
  std::uint32_t cand[kBuf + 4];
  int n = 0;
  double acc = 0.0;
  // The exact test and the terms of the survivors.
  auto flush = [&] {
    if (kStats) stats->candidates += n;
    for (int k = 0; k < n; ++k) {
      __builtin_prefetch(&kernels_[cand[std::min(k + 4, n - 1)]]);
      const Exact& K = kernels_[cand[k]];
      const double dx = K.x - p.x(), dy = K.y - p.y(), dz = K.z - p.z();
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double t = std::abs(K.qw * q.w() + K.qx * q.x() + K.qy * q.y() + K.qz * q.z());
      if (d2 > r2_ || t < cut_q_) continue;
      if (kStats) ++stats->summed;
      double term = K.w * exp_nonpositive(-d2 * inv_2sp2_ + kappa_ * (t - 1.0));
      if (!antipodal_flat_) {
        const double x = 2.0 * kappa_ * t;
        term *= x < 40.0 ? 0.5 * (1.0 + std::exp(-x)) : 0.5;
      }
      acc += term;
    }
    n = 0;
  };
  // Squared distances from p to the slabs of the rows (at most 4 cells: cell_ >= r / 1.3).
  double dy2[8];
  const int ny = std::min(y1 - y0 + 1, 8);
  for (int k = 0; k < ny; ++k) {
    const double dy = gap(p.y(), (y0 + k) * cell_, cell_);
    dy2[k] = dy * dy;
  }
  // The runs of kernels first, then their first passes: the runs' table
  // loads are independent of each other and overlap, and every run's first
  // block is requested before any is read (the evaluation waits on memory).
  // At most 4 z rows (cell_ >= r / 1.3) of at most 8 y rows each.
  constexpr int kMaxRuns = 32;
  std::uint32_t run_b[kMaxRuns], run_e[kMaxRuns];
  int runs = 0;
  for (int z = z0; z <= z1; ++z) {
    const double dz = gap(p.z(), z * cell_, cell_);
    const double rem_z = r2_ - dz * dz;
    if (rem_z < 0) continue;
    const Row* row = rows_.data() + static_cast<std::size_t>(z) * ny_ + y0;
    for (int k = 0; k < ny; ++k, ++row) {
      const double rem = rem_z - dy2[k];
      if (rem < 0 || row->xlo > row->xhi) continue;
      const double half = std::sqrt(rem);
      const int x0 = std::max(row->xlo, cell_floor_x(p.x() - half));
      const int x1 = std::min(row->xhi, cell_floor_x(p.x() + half));
      if (x0 > x1) continue;
      GENGRASP_CHECK(runs < kMaxRuns, "more rows in the query ball than the run buffer holds");
      const std::uint32_t* starts = start_.data() + row->off - row->xlo;
      run_b[runs] = starts[x0], run_e[runs] = starts[x1 + 1];
      if (kStats) ++stats->rows, stats->visited += run_e[runs] - run_b[runs];
      ++runs;
    }
  }
  for (int r = 0; r < runs; ++r) __builtin_prefetch(blocks_.data() + run_b[r] / 4);
  for (int r = 0; r < runs; ++r) {
    // In pieces of at most half the buffer, so survivors always fit.
    for (std::uint32_t c = run_b[r]; c < run_e[r]; c += kBuf / 2) {
      n = first_pass(blocks_.data(), c, std::min(run_e[r], c + kBuf / 2), fq, cand, n);
      if (n > kBuf / 2) flush();
    }
  }
  flush();
  return acc > 0 ? std::log(acc) + log_scale_ : kNegInf;
}

}  // namespace gengrasp
