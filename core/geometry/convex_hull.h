// Convex hull of a point set in 3D.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

// The convex hull as a closed triangle mesh with outward faces, holding only
// the hull's vertices. Incremental construction, farthest points first,
// O(n h) for n points and h hull faces. Points within a relative tolerance
// (1e-9 of the bounds' diagonal) of the hull are not added. Returns an empty
// mesh when the points span no volume (fewer than 4, or coplanar).
TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points);

// Volume of the convex hull of the points (0 when degenerate).
double hull_volume(const std::vector<Eigen::Vector3d>& points);

}  // namespace gengrasp
