// MJCF for a hand from the project's hand model (core/hand), written directly
// rather than through MuJoCo's URDF importer (which in 2.2.2 drops <mimic>,
// merges fixed links and strips mesh folders; see simulation.md).
//
// One body per link with the link's frame, inertial and collision geometry
// (boxes, cylinders and spheres as primitives; meshes as convex-hull mesh
// geoms); one MuJoCo joint per moving URDF joint, with its limits; mimic
// joints coupled to their source by joint equality constraints; one position
// actuator per actuated joint with the URDF effort as its force bound. The
// wrist link is a free body welded to a mocap body: moving the mocap body
// moves the hand in 6 DOF (simulation.md, "free-floating hand").
// Hand geoms collide with the object and the table but not with each other.
#pragma once

#include <string>
#include <vector>

#include "core/hand/hand_model.h"
#include "hardware/sim/mujoco/mjcf.h"

namespace gengrasp::sim {

struct HandMjcfOptions {
  double friction = 0.6;          // sliding friction of the hand's geoms
  double position_gain_rad = 0.15;  // joint error [rad or m] at which an actuator reaches its effort
  double default_effort = 1.0;    // N m (or N) for joints whose URDF gives no effort
  double armature = 0.005;        // kg m^2 reflected rotor inertia per joint (stabilises light links)
  double damping_ratio = 1.0;     // joint damping relative to critical for kp and the armature
  double weld_timeconst = 0.01;   // s, stiffness of the wrist's weld to its mocap body
  double min_mass = 0.001;        // kg, links without mass get this (MuJoCo needs mass to move)
};

// MuJoCo names of the hand's parts.
std::string hand_body_name(const HandModel& hand, int link);
std::string hand_joint_name(const HandModel& hand, int joint);
std::string hand_actuator_name(const HandModel& hand, int dof);
inline constexpr const char* kHandMocapBody = "hand_mocap";

// Adds the hand, its wrist and the mocap body at X_WH, its joints at
// zero (set qpos and ctrl after loading), to `parts`.
void add_hand(const HandModel& hand, const Pose& X_WH, const HandMjcfOptions& options, MjcfParts& parts);

}  // namespace gengrasp::sim
