// The answer of every closest-point query on a surface: where, which way, how far.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace gengrasp {

// Closest point of a surface to a query point q, in the frame the query was asked in.
struct SurfacePoint {
  // Closest point of the surface (the point a of method.md, Eq. 10).
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Unit outward direction: the gradient of the signed distance at q, i.e. (q - p) / |q - p|
  // outside and (p - q) / |p - q| inside; the face normal when q lies on the surface.
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  // Signed distance from q to the surface [m]: negative inside the solid.
  double signed_distance = std::numeric_limits<double>::infinity();
};

}  // namespace gengrasp
