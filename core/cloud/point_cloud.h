// A point cloud of one view: positions, optional normals, organisation and the
// camera pose.
//
// Frames: positions (and normals) are expressed in the cloud's frame W, and
// X_WC is the camera (sensor) pose in that same frame, so the viewpoint that
// normals face is X_WC.translation(). A raw capture has X_WC = identity and W
// is the camera's optical frame (z forward, x right, y down); a registered view
// has its points in the world and X_WC is where the camera stood. This is the
// meaning of the PCD VIEWPOINT field (position, then quaternion w x y z).
//
// Organised clouds (depth images, organised PCDs) keep width x height points in
// row-major order with NaN positions where the sensor saw nothing; unorganised
// clouds have height == 1. Public header: Eigen and std only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <array>
#include <cstdint>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;   // p_W, metres; NaN marks a missing point
  std::vector<Eigen::Vector3f> normals;  // empty, or one unit normal per point
  // Empty, or one colour per point (r, g, b) as the file gave it (PCD rgb/rgba, PLY red/green/
  // blue). Only drawing uses it; steps that drop or reorder points do not keep it, and
  // has_colors() is false once its size no longer matches.
  std::vector<std::array<std::uint8_t, 3>> colors;
  std::uint32_t width = 0;               // points per row (== size() when unorganised)
  std::uint32_t height = 1;              // rows; 1 when unorganised
  Pose X_WC = Pose::Identity();          // camera pose in the cloud's frame
  std::string source;                    // file it came from, for messages; may be empty

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_normals() const { return !normals.empty() && normals.size() == points.size(); }
  bool has_colors() const { return !colors.empty() && colors.size() == points.size(); }
  bool is_organised() const { return height > 1; }
  // Camera position in the cloud's frame: the point normals are oriented towards.
  Eigen::Vector3d viewpoint() const { return X_WC.translation(); }
  // The name to use in messages: source, or "<cloud>" when unnamed.
  std::string name() const { return source.empty() ? std::string("<cloud>") : source; }
};

// True when all three coordinates are finite.
inline bool is_finite_point(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// Sets width = size(), height = 1 (after points were added or removed).
void make_unorganised(PointCloud& cloud);

// The points with the given indices (normals too when present); unorganised;
// X_WC and source are kept.
PointCloud select_points(const PointCloud& cloud, const std::vector<int>& indices);

// The finite points, unorganised. `kept` (optional) receives their indices in `cloud`.
PointCloud finite_points(const PointCloud& cloud, std::vector<int>* kept = nullptr);

// The cloud expressed in frame A, given X_AW: points and normals are moved,
// and the camera pose becomes X_AC = X_AW * X_WC.
PointCloud transformed(const PointCloud& cloud, const Pose& X_AW);

// Multiplies positions and the camera translation by `scale` (units to metres,
// e.g. 0.001 for millimetres). Throws InputError for a non-positive scale.
void scale_cloud(PointCloud& cloud, double scale);

}  // namespace gengrasp
