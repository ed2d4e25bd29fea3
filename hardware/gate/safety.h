// The gate's safety checks on an approved grasp's motion, made before anything
// moves (and already when the grasp is approved):
//   - joint limits: every moving joint (mimic joints through their source) at
//     the pre-grasp, grasp and squeeze configurations, within the URDF's
//     [lower, upper] (+- limit_tolerance). The motion interpolates linearly
//     between these, so the ends bound it.
//   - joint velocity limits: the peak speed of every moving joint in every
//     segment of the timed trajectory (1.5 |dq| / T under smoothstep timing,
//     timed_trajectory.h) against the URDF's <limit velocity>, or
//     default_velocity_limit where the URDF gives none (0 or absent).
//   - the table: the hand's collision geometry at path_samples + 1
//     configurations of the reach (wrist and fingers together, by arc length)
//     and of the close, against the half-space z <= table_height +
//     table_clearance of the world frame (simulation.md: the table top is z = 0),
//     or beneath table_plane (the plane the view's fit found) when one is given.
//   - the workspace: every wrist point of the timed motion inside [workspace_min, workspace_max].
// Wrist speeds are reported, not limited: the timing bounds them by
// construction (1.5 reach_speed at most).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/hand/collision.h"
#include "core/hand/hand_model.h"
#include <Eigen/Core>
#include <optional>

#include "hardware/gate/timed_trajectory.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::hardware {

struct SafetyParams {
  double default_velocity_limit = 1.0;  // rad/s (m/s for prismatic joints) where the URDF gives no limit
  double velocity_scale = 1.0;          // fraction of each joint's velocity limit allowed
  double limit_tolerance = 1e-6;        // rad (m) beyond a joint limit still accepted (rounding in files)
  double table_height = 0.0;            // m: the table top is the plane z = table_height of the world
  // The table the view showed (GRASPS.json "table", fitted to a camera-frame scan): the plane
  // n.p + d = 0, n a unit normal towards the object; when set it replaces z = table_height.
  std::optional<Eigen::Vector4d> table_plane;
  double table_clearance = 0.001;       // m: links closer to the table top than this refuse the path
  int path_samples = 24;                // intervals checked along the reach and along the close
  // The box the wrist must stay in, in the grasps' frame (the world of a simulated scene, the
  // camera of a camera-frame scan): every commanded wrist point of the timed motion.
  Eigen::Vector3d workspace_min{-1.5, -1.5, -1.5};  // m
  Eigen::Vector3d workspace_max{1.5, 1.5, 2.5};     // m (a camera looks along +z)
};

struct SafetyReport {
  bool ok = true;
  std::string reason;                // when not ok: "joint_limit", "velocity_limit", "workspace" or "table_collision"
  std::string message;               // when not ok: what, where and by how much
  double peak_velocity_ratio = 0.0;  // largest joint speed / its limit over the motion
  std::string peak_joint;            // the joint reaching it
  std::string peak_phase;
  double peak_wrist_speed = 0.0;   // m/s, along the reach
  int configurations_checked = 0;  // against the table
};

// The velocity limit the gate applies to joint `j` of `hand`.
double joint_velocity_limit(const HandModel& hand, int joint, const SafetyParams& params);

// Checks `grasp` moving as `motion` (time_parametrise of the same grasp).
// `collision` must be built from `hand`.
SafetyReport check_safety(const HandModel& hand, const HandCollision& collision, const motion::Grasp& grasp,
                          const TimedTrajectory& motion, const SafetyParams& params = {});

// The report as JSON (for audit lines and the approval's printout).
nlohmann::json safety_json(const SafetyReport& report);

}  // namespace gengrasp::hardware
