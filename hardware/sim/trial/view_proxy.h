// The object as one view shows it, built for the simulator: a stand-in on which
// candidate grasps can be tried before one is chosen (physics_check.h). It is
// made from the view alone (the object's points above the fitted table and
// the camera's position), never from the object's mesh or scene file.
//
// The visible surface is cut into cubes of `cell` metres; the points of each
// cube, with copies pushed `shell` metres further along the camera's rays,
// make one convex piece (a thick patch of the surface the fingers can press
// on). Its lowest points are carried down to the table, which the view hid
// with the table's own points. The unseen back is guessed by turning the
// visible points half a turn about a vertical axis behind them (unseen_axis,
// core/inference/unseen_side.h), in pieces made the same way. The mass is unknown from a view: the convex hull of
// front and back at `density` (300 kg/m^3), within bounds.
//
// When a sphere, a cylinder (lying or standing) or a box resting on the table
// explains the seen points (core/cloud/primitive_fit.h), that primitive,
// closed and smooth, is the stand-in instead: patches of a lying tube's
// visible half leave its underside open, patches of a ball are facets that
// catch the fingers, and a carton's guessed back is its seen front turned.
//
// Frame T: the table's top is z = 0 (its normal +z, towards the camera), the
// origin under the object's centroid. The proxy's scene, object and grasps
// live in T; X_TW takes the view's frame W there.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/cloud/primitive_fit.h"
#include "core/common/pose.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::sim {

struct ViewProxyParams {
  double cell = 0.025;          // m: edge of the cubes the surface is cut into (one piece each)
  double overlap = 0.003;       // m: a cube's piece takes the points this far outside it (no gaps)
  double shell = 0.01;          // m: how far each piece reaches behind the surface, along the rays
  bool back = true;             // add the guessed unseen back
  // An object whose lowest seen point is under rest_height rests on the table: its points within
  // base_band of that lowest one are copied down onto the table (the view lost them with its points).
  double rest_height = 0.02;    // m
  double base_band = 0.004;     // m
  // kg/m^3 of the hull of front and back. Household objects are hollow or shaped inside their
  // hull: at simulation.md's 500 kg/m^3 the guess was 1.7 times the real mass (median of the 64
  // validation and tuning cases), and 300 chose better there (README, The study).
  double density = 300.0;
  double min_mass = 0.05;       // kg: bounds on that guess
  double max_mass = 1.5;
  int min_piece_points = 4;     // a cube with fewer points makes no piece
  int max_pieces = 300;         // the largest cubes first beyond this
  bool primitives = true;       // a fitted sphere, cylinder or box, when one explains the points
  PrimitiveFitParams fit;
};

struct ViewProxy {
  Scene scene;             // the table, in T (2 m square, under the object)
  ObjectModel object;      // pieces in T; the object's frame is T
  SettledObject settled;   // at rest where seen (X_WO = identity in T)
  Pose X_TW = Pose::Identity();
  int front_pieces = 0, back_pieces = 0;
  PrimitiveFit primitive;  // kind kNone: made of patches
  PrimitiveFit sphere_fit, cylinder_fit;  // the fits tried, accepted or not (for records)
  PrimitiveFit standing_fit, box_fit;     // (tried when ViewProxyParams::fit asks for them)
};

// `p_W` are the object's points (the planner's prepared object), `table` the
// plane n.p + d = 0 in W with n towards the camera, `p_WCamera` the camera's
// position. Throws InputError when the points make no piece (fewer than the
// minimum per cube everywhere, or all below the table).
ViewProxy make_view_proxy(const std::vector<Eigen::Vector3d>& p_W, const Eigen::Vector4d& table,
                          const Eigen::Vector3d& p_WCamera, const ViewProxyParams& params = {});

}  // namespace gengrasp::sim
