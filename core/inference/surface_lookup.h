// A voxel lookup of the test object's surface features for the density
// divergence of the new query-density weighting (Eq. 29 via Eq. 21, Kopicki 2019):
// each voxel near the surface stores copies of its few nearest features (their
// positions and normals inline, so a lookup reads one short contiguous record),
// so d_kd of a transformed prototype kernel costs one lookup and a handful of
// dot products. Query densities ask it about a million times each.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/cloud/features.h"
#include "core/learning/model_distance.h"

namespace gengrasp {

struct SurfaceLookupParams {
  double voxel = 0.0025;     // m: voxel edge of the lookup grid
  int neighbours = 4;        // features stored per voxel (nearest by position), at most 8
  double margin = 0.012;     // m: grid extends this far beyond the features' bounds
};

class SurfaceLookup {
 public:
  SurfaceLookup() = default;
  SurfaceLookup(const SurfaceFeatures& features, const ModelDistanceParams& distance,
                const SurfaceLookupParams& params = {});

  // d_kd of a kernel at p_W with normal n_W against the test surface (Eq. 20),
  // over the stored neighbours of p_W's voxel; cap() outside the grid or when
  // no feature lies within the search radius.
  double kernel_distance(const Eigen::Vector3f& p_W, const Eigen::Vector3f& n_W) const;
  double cap() const { return distance_.cap(); }
  std::size_t num_voxels() const { return voxel_.size(); }

 private:
  struct Near {
    Eigen::Vector3f p, n;  // a feature's position and normal
  };
  ModelDistanceParams distance_;
  std::vector<std::int32_t> voxel_;  // per voxel: its record, -1 = no feature near
  std::vector<std::uint8_t> count_;  // per record: features stored (1 .. k_)
  std::vector<Near> near_;           // per record: k_ slots, nearest first
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  float inv_voxel_ = 1.0f;
  int k_ = 4;
};

}  // namespace gengrasp
