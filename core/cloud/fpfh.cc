// FPFH descriptors (Rusu, Blodow & Beetz 2009, "Fast Point Feature
// Histograms"), paper Sec. 4.2. The pair features come from PCL
// (pcl::computePairFeatures); the histograms are accumulated here over the
// project's spatial grid, in parallel. (PCL's FPFHEstimation class is not
// used: its Eigen members are allocated inside libpcl_features and freed in
// our code, which breaks under AddressSanitizer builds.)
//
// SPFH(p): three 11-bin histograms of the pair features (alpha in [-pi, pi],
// phi and theta cosines in [-1, 1]) between p and each neighbour within the
// radius, each histogram summing to 100.
// FPFH(p) = SPFH(p) + (1/k) sum_i SPFH(p_i) / w_i, w_i = |p - p_i|, then each
// of the three histograms rescaled to sum to 100.
#include <pcl/features/pfh_tools.h>

#include <cmath>

#include "core/cloud/features.h"
#include "core/common/parallel.h"
#include "core/cloud/spatial_grid.h"

namespace gengrasp {
namespace {

constexpr int kBins = 11;
constexpr float kPi = 3.14159265358979f;

int bin_of(float v, float lo, float hi) {
  const int b = static_cast<int>(std::floor(kBins * (v - lo) / (hi - lo)));
  return b < 0 ? 0 : (b >= kBins ? kBins - 1 : b);
}

// SPFH of point i over its neighbours `nb` (i itself skipped).
void spfh(const std::vector<Eigen::Vector4f>& p, const std::vector<Eigen::Vector4f>& n, int i,
          const std::vector<int>& nb, FpfhHistogram& out) {
  out.fill(0.0f);
  int pairs = 0;
  float f1, f2, f3, f4;
  for (int j : nb) {
    if (j == i || !pcl::computePairFeatures(p[i], n[i], p[j], n[j], f1, f2, f3, f4)) continue;
    out[bin_of(f1, -kPi, kPi)] += 1;
    out[kBins + bin_of(f2, -1, 1)] += 1;
    out[2 * kBins + bin_of(f3, -1, 1)] += 1;
    ++pairs;
  }
  if (pairs > 0)
    for (float& v : out) v *= 100.0f / pairs;
}

}  // namespace

std::vector<FpfhHistogram> compute_fpfh(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<Eigen::Vector3f>& normals,
                                        double radius, int threads) {
  const std::size_t n = points.size();
  std::vector<FpfhHistogram> simple(n), out(n);
  if (n == 0) return out;
  std::vector<Eigen::Vector4f> p4(n), n4(n);
  for (std::size_t i = 0; i < n; ++i) {
    p4[i] << points[i], 0.0f;
    n4[i] << normals[i], 0.0f;
  }
  SpatialGrid grid;
  grid.build(points, radius);
  const int t = parallel::thread_count(threads, n, 500);
  parallel::for_chunks(n, t, [&](std::size_t b, std::size_t e) {
    std::vector<int> nb;
    for (std::size_t i = b; i < e; ++i) {
      grid.radius_search(points, points[i].cast<double>(), radius, nb);
      spfh(p4, n4, static_cast<int>(i), nb, simple[i]);
    }
  });
  parallel::for_chunks(n, t, [&](std::size_t b, std::size_t e) {
    std::vector<int> nb;
    for (std::size_t i = b; i < e; ++i) {
      grid.radius_search(points, points[i].cast<double>(), radius, nb);
      FpfhHistogram h = simple[i];
      const float k = nb.size() > 1 ? static_cast<float>(nb.size() - 1) : 1.0f;
      for (int j : nb) {
        const float w = (points[j] - points[i]).norm();
        if (!(w > 0)) continue;  // the point itself, or a duplicate
        const float s = 1.0f / (k * w);
        for (int m = 0; m < 3 * kBins; ++m) h[m] += s * simple[j][m];
      }
      for (int g = 0; g < 3; ++g) {
        float sum = 0;
        for (int m = 0; m < kBins; ++m) sum += h[g * kBins + m];
        const float scale = sum > 0 ? 100.0f / sum : 0.0f;
        for (int m = 0; m < kBins; ++m) h[g * kBins + m] *= scale;
      }
      out[i] = h;
    }
  });
  return out;
}

}  // namespace gengrasp
