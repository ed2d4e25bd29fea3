// Spheres, cylinders (lying or standing) and boxes resting on a table, fitted
// to the points one view shows of an object. A ball, a tube, a can or a carton
// is far better described by its primitive than by patches of its visible half: the stand-in the physics check
// grasps (hardware/sim/trial/view_proxy.h) then has a closed underside and a smooth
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
  // Standing cylinders and boxes (their bottoms unseen: the view loses the object's lowest
  // centimetre with the table's points) when their lowest seen point is at most this high.
  bool standing_cylinders = true;
  bool boxes = true;
  double stand_height = 0.02;   // m
  double min_box_side = 0.02;   // m: a box's sides (and height) within these
  double max_box_side = 0.40;
  int box_yaws = 45;            // box orientations tried over a quarter turn
};

struct PrimitiveFit {
  enum class Kind { kNone, kSphere, kCylinder, kBox };
  Kind kind = Kind::kNone;
  // Sphere: its centre; cylinder: the axis point midway along its length; box: its centre.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // cylinder axis (unit); box: its first side's direction (horizontal)
  double radius = 0.0;
  double length = 0.0;          // cylinder length along the axis
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: along `axis`, across it (horizontal), height
  double rms = 0.0;             // m: root-mean-square distance of the points to the surface
  double inliers = 0.0;         // fraction within tolerance
  double facing = 0.0;          // of those, the fraction whose outward normal faces the camera
};

// Algebraic least-squares sphere through the points (|p|^2 = 2 c.p + k), refined
// by a few Gauss-Newton steps on the geometric distance; inliers within
// params.tolerance. Kind kNone when fewer
// than 10 points or a degenerate fit.
PrimitiveFit fit_sphere(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// The best lying cylinder (axis horizontal, tried every 180/horizontal_axes deg,
// circle fitted in the plane across it): least-squares circle of the points
// projected along the axis. Kind kNone when fewer than 10 points.
PrimitiveFit fit_resting_cylinder(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// A standing cylinder (axis vertical, from the table to the top the points
// show): the circle of the wall's points (below the top), the top face's
// points explained too. Kind kNone when fewer than 10 wall points.
PrimitiveFit fit_standing_cylinder(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// A box standing on the table, turned about the vertical (tried every
// 90/box_yaws deg): its sides the extent of the points along each turned
// axis, from the table to their top; the yaw that explains the most points
// (within tolerance of a face) wins. Kind kNone when fewer than 10 points.
PrimitiveFit fit_resting_box(const std::vector<Eigen::Vector3d>& p, const PrimitiveFitParams& params = {});

// The primitive that explains the points seen from p_Camera (inlier fraction,
// size and facing within params, resting on the table, seen from outside): of
// those that do, the one with the smallest rms; kNone when none does. Standing
// cylinders and boxes are tried when params ask for them. The fits tried,
// accepted or not, in *sphere, *cylinder (lying), *standing and *box when given (for records).
PrimitiveFit fit_resting_primitive(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& p_Camera,
                                   const PrimitiveFitParams& params = {},
                                   PrimitiveFit* sphere = nullptr, PrimitiveFit* cylinder = nullptr,
                                   PrimitiveFit* standing = nullptr, PrimitiveFit* box = nullptr);

}  // namespace gengrasp
