// Exact closest points and signed distances for the URDF primitives.
//
// Every function works in the primitive's own frame, with URDF's conventions: the box and
// the cylinder are centred at the origin and the cylinder's axis is z.
#pragma once

#include <Eigen/Core>

#include "core/hand/surface_point.h"

namespace gengrasp {

// Box with half edge lengths `half_size` [m] (all > 0); p: query point in the box frame.
SurfacePoint closest_on_box(const Eigen::Vector3d& half_size, const Eigen::Vector3d& p);

// Sphere of `radius` [m] centred at the origin.
SurfacePoint closest_on_sphere(double radius, const Eigen::Vector3d& p);

// Solid cylinder of `radius` [m] along z from -half_length to +half_length [m].
SurfacePoint closest_on_cylinder(double radius, double half_length, const Eigen::Vector3d& p);

// Signed distances only (cheaper: no closest point or normal).
double signed_distance_box(const Eigen::Vector3d& half_size, const Eigen::Vector3d& p);
double signed_distance_cylinder(double radius, double half_length, const Eigen::Vector3d& p);

}  // namespace gengrasp
