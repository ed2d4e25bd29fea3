// Spheres and cylinders resting on a table, fitted to the points one view shows
// of an object. A ball, a lying tube or a can is far better described by its
// primitive than by patches of its visible half: the stand-in the physics check
// grasps (hardware/sim/view_proxy.h) then has a closed underside and a smooth
// surface, as the object has, instead of an open C-section or facets that
// catch the fingers. Frame: the table's top is z = 0, up is +z.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gengrasp {

struct PrimitiveFitParams {
  double tolerance = 0.003;     // m: a point within this of the surface is explained by it
  double min_inliers = 0.75;    // fraction of the points the primitive must explain
  double min_radius = 0.01;     // m: bounds on a plausible household primitive
  double max_radius = 0.15;
  double rest_tolerance = 0.01; // m: a lying primitive's lowest point lies this close to the table
  int horizontal_axes = 36;     // lying-cylinder axis directions tried over half a turn
  // The view sees a ball or a lying tube from outside: of the points the surface explains,
  // this fraction faces the camera (outward normal towards it). The inside of a trough or a
  // bowl fits a circle too, but faces away.
  double min_facing = 0.9;
};

struct PrimitiveFit {
  enum class Kind { kNone, kSphere, kCylinder };
  Kind kind = Kind::kNone;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // sphere centre; cylinder: axis point midway along its length
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // cylinder axis (unit)
  double radius = 0.0;
  double length = 0.0;          // cylinder length along the axis
  double rms = 0.0;             // m: root-mean-square distance of the points to the surface
  double inliers = 0.0;         // fraction within tolerance
  double facing = 0.0;          // of those, the fraction whose outward normal faces the camera
};

// Algebraic least-squares sphere through the points (|p|^2 = 2 c.p + k), refined
// by a few Gauss-Newton steps on the geometric distance; inliers within
// params.tolerance. Kind kNone when fewer
// than 10 points or a degenerate fit.
PrimitiveFit fit_sphere(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// The best cylinder with a vertical axis (standing, from the table to the top
// point) or a horizontal one (lying, axis tried every 180/horizontal_axes deg,
// circle fitted in the plane across it): least-squares circle of the points
// projected along the axis. Kind kNone when fewer than 10 points.
PrimitiveFit fit_resting_cylinder(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// The primitive that explains the points seen from p_Camera (inlier fraction,
// radius and facing within params, a sphere or lying cylinder resting on the
// table, seen from outside), the sphere when
// both do and it has the smaller rms; kNone when neither does. The two fits
// tried, accepted or not, in *sphere and *cylinder when given (for records).
PrimitiveFit fit_resting_primitive(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& p_Camera,
                                   const PrimitiveFitParams& params = {},
                                   PrimitiveFit* sphere = nullptr, PrimitiveFit* cylinder = nullptr);

}  // namespace gengrasp
