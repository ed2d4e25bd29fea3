#include "core/cloud/cloud_filters.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/cloud/spatial_grid.h"
#include "core/common/error.h"
#include "core/common/number_list.h"

namespace gengrasp {

WorkspaceBox parse_workspace(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_number_list(text, what);
  if (v.size() != 6) throw InputError(what, "expected X0,Y0,Z0,X1,Y1,Z1 (6 numbers, metres)");
  WorkspaceBox box;
  for (int k = 0; k < 3; ++k) {
    box.min[k] = std::min(v[k], v[k + 3]);
    box.max[k] = std::max(v[k], v[k + 3]);
  }
  return box;
}

PointCloud crop_box(const PointCloud& cloud, const WorkspaceBox& box) {
  std::vector<int> keep;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_finite_point(cloud.points[i]) && box.contains(cloud.points[i]))
      keep.push_back(static_cast<int>(i));
  return select_points(cloud, keep);
}

PointCloud voxel_downsample(const PointCloud& cloud, double leaf) {
  std::vector<int> finite;
  PointCloud in = finite_points(cloud, &finite);
  if (!(leaf > 0)) return in;
  using Key = std::array<std::int64_t, 3>;
  std::vector<std::pair<Key, int>> keyed(in.size());
  const double inv = 1.0 / leaf;
  for (std::size_t i = 0; i < in.size(); ++i) {
    Key k;
    for (int a = 0; a < 3; ++a)
      k[a] = static_cast<std::int64_t>(std::clamp(std::floor(in.points[i][a] * inv), -4e18, 4e18));
    keyed[i] = {k, static_cast<int>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  PointCloud out;
  out.X_WC = cloud.X_WC;
  out.source = cloud.source;
  const bool normals = in.has_normals();
  for (std::size_t b = 0; b < keyed.size();) {
    std::size_t e = b;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), nsum = Eigen::Vector3d::Zero();
    while (e < keyed.size() && keyed[e].first == keyed[b].first) {
      sum += in.points[keyed[e].second].cast<double>();
      if (normals && is_finite_point(in.normals[keyed[e].second]))
        nsum += in.normals[keyed[e].second].cast<double>();
      ++e;
    }
    out.points.push_back((sum / static_cast<double>(e - b)).cast<float>());
    if (normals) {
      const double len = nsum.norm();
      out.normals.push_back(len > 0 ? Eigen::Vector3f((nsum / len).cast<float>())
                                    : Eigen::Vector3f::Constant(std::nanf("")));
    }
    b = e;
  }
  make_unorganised(out);
  return out;
}

namespace {

// A cell edge for k-nearest-neighbour searches: about k points in a cell of a
// sampled surface (points per cell grow with the edge squared), from a first
// count of occupied cells at 5 mm.
double knn_cell(const std::vector<Eigen::Vector3f>& points, int k) {
  SpatialGrid probe;
  const double c0 = 0.005;
  probe.build(points, c0);
  const std::size_t cells = probe.cell_count();
  const double per_cell = static_cast<double>(points.size()) / static_cast<double>(std::max<std::size_t>(cells, 1));
  return c0 * std::clamp(std::sqrt(static_cast<double>(k) / per_cell), 0.25, 16.0);
}

}  // namespace

// The mean distance of every point to its k nearest others, then PCL's rule:
// drop points whose mean exceeds the mean of all plus stddev times their
// sample standard deviation. Neighbours come from a uniform grid: a cube of
// half-edge r holds the ball of radius r, so once k others lie within r the
// k nearest are among the cube's points; otherwise r doubles.
PointCloud remove_statistical_outliers(const PointCloud& cloud, const OutlierParams& params) {
  PointCloud in = finite_points(cloud);
  const int k = params.neighbours;
  if (k <= 0 || in.size() <= static_cast<std::size_t>(k)) return in;
  const std::size_t n = in.size();
  const double cell = knn_cell(in.points, k);
  SpatialGrid grid;
  grid.build(in.points, cell);
  std::vector<double> mean_distance(n);
  {  // serial: views are prepared in parallel already
    std::vector<float> d2;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f p = in.points[i];
      for (double r = 0.6 * cell;; r *= 2.0) {  // the ball of 0.6 cells holds about 1.1 k points
        d2.clear();
        grid.for_each_range(p.cast<double>(), r, [&](std::uint32_t b, std::uint32_t e) {
          for (std::uint32_t j = b; j < e; ++j) {
            const int o = grid.order()[j];
            if (static_cast<std::size_t>(o) != i) d2.push_back((in.points[o] - p).squaredNorm());
          }
        });
        if (d2.size() < static_cast<std::size_t>(k)) {
          if (d2.size() + 1 >= n) break;  // everything is in the cube: fewer than k others exist
          continue;
        }
        std::nth_element(d2.begin(), d2.begin() + (k - 1), d2.end());
        if (d2[static_cast<std::size_t>(k - 1)] <= static_cast<float>(r * r) || d2.size() + 1 >= n) break;
      }
      double sum = 0.0;
      const std::size_t m = std::min(d2.size(), static_cast<std::size_t>(k));
      for (std::size_t j = 0; j < m; ++j) sum += std::sqrt(static_cast<double>(d2[j]));
      mean_distance[i] = sum / k;
    }
  }
  double sum = 0.0, sum2 = 0.0;
  for (double d : mean_distance) sum += d, sum2 += d * d;
  const double mean = sum / static_cast<double>(n);
  const double variance = std::max(0.0, (sum2 - sum * sum / static_cast<double>(n)) / static_cast<double>(n - 1));
  const double threshold = mean + params.stddev * std::sqrt(variance);
  std::vector<int> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (mean_distance[i] <= threshold) kept.push_back(static_cast<int>(i));
  return select_points(in, kept);
}

// Flood fill over a grid with cells of the tolerance: a point joins the
// cluster of every point within the tolerance of it.
std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud, const ClusterParams& params) {
  std::vector<int> finite;
  const PointCloud in = finite_points(cloud, &finite);
  std::vector<std::vector<int>> clusters;
  if (in.empty() || !(params.tolerance > 0)) return clusters;
  SpatialGrid grid;
  grid.build(in.points, params.tolerance);
  const float tol2 = static_cast<float>(params.tolerance * params.tolerance);
  std::vector<char> seen(in.size(), 0);
  std::vector<int> members;
  for (std::size_t seed = 0; seed < in.size(); ++seed) {
    if (seen[seed]) continue;
    members.assign(1, static_cast<int>(seed));
    seen[seed] = 1;
    for (std::size_t head = 0; head < members.size(); ++head) {
      const Eigen::Vector3f p = in.points[static_cast<std::size_t>(members[head])];
      grid.for_each_range(p.cast<double>(), params.tolerance, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          const int o = grid.order()[j];
          if (!seen[static_cast<std::size_t>(o)] && (in.points[static_cast<std::size_t>(o)] - p).squaredNorm() <= tol2) {
            seen[static_cast<std::size_t>(o)] = 1;
            members.push_back(o);
          }
        }
      });
    }
    const int size = static_cast<int>(members.size());
    if (size < std::max(1, params.min_size) || size > params.max_size) continue;
    std::vector<int> idx;
    idx.reserve(members.size());
    for (int i : members) idx.push_back(finite[static_cast<std::size_t>(i)]);
    std::sort(idx.begin(), idx.end());
    clusters.push_back(std::move(idx));
  }
  // Largest first; ties by first index, so the order is deterministic.
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace gengrasp
