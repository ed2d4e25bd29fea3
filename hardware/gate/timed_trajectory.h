// The approved grasp as a motion in time: what the gate checks for velocity and
// what both hand drivers carry out, so the simulation and a real controller
// move the hand the same way.
//
// Timing (the simulated trial's by construction: hardware/motion/motion.h, ReachTiming):
//   pregrasp  [0, T0]        at rest at the pre-grasp (first wrist pose, pre-shape)
//   reach     [T0, T0 + Tr]  wrist along its path, fingers pre-shape -> grasp
//   close     [.., + Tc]     wrist at the grasp pose, fingers grasp -> squeeze
//   grip      [.., + Th]     holding the squeeze
// with T0 = pregrasp_time, Tr = max(min_reach_time, L / reach_speed, Tq) where L
// is the wrist path's length (metres plus 0.1 m per radian of turning),
// Tc = max(close_time, Tq) and Th = close_hold; Tq is the segment's
// min_segment_time (hardware/motion/motion.h): no joint passes joint_speed_fraction
// of its velocity limit. Within reach and close the progress is
// the smoothstep s(f) = 3f^2 - 2f^3 of the segment's time fraction f, so every
// segment starts and ends at rest and a joint moving by dq in time T peaks at
// 1.5 |dq| / T (at f = 1/2). Joints move linearly in s (no wrapping: the
// values sent are the values interpolated).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "hardware/motion/grasp.h"
#include "hardware/motion/motion.h"

namespace gengrasp::hardware {

struct TrajectoryTiming {
  double pregrasp_time = 0.2;   // s at rest at the pre-grasp before moving
  double reach_speed = 0.15;    // m/s on average along the wrist path (0.1 m per rad of turning)
  double min_reach_time = 0.5;  // s, the shortest reach
  // Open reach: the fingers keep the pre-grasp shape along the wrist path and
  // shape to the grasp at the grasp pose, in shape_time at least (motion.h).
  motion::ReachStyle reach_style = motion::ReachStyle::kOpenReach;
  double shape_time = 0.4;      // s
  double close_time = 0.6;      // s from the grasp to the squeeze configuration
  double close_hold = 0.3;      // s holding the squeeze
  double joint_speed_fraction = 0.9;    // of each joint's velocity limit, at most (reach and close stretch)
  double default_velocity_limit = 1.0;  // rad/s (m/s) where the URDF gives none (the gate's default too)
  double sample_period = 0.02;  // s between the points sent to a controller (50 Hz)
};

// The ranges a timing read from outside must lie in (and the longest motion time_parametrise
// builds): a motion of minutes at most, sampled at 1 kHz at most.
constexpr double kMaxPhaseTime = 60.0;       // s, each of pregrasp_time, min_reach_time, shape, close, hold
constexpr double kMinReachSpeed = 0.01;      // m/s
constexpr double kMaxReachSpeed = 2.0;       // m/s
constexpr double kMinSamplePeriod = 0.001;   // s
constexpr double kMaxVelocityLimit = 20.0;   // rad/s (m/s)
constexpr double kMaxMotionDuration = 300.0; // s, the whole motion

// The timing as JSON (the approval record's "timing") and back; from_json
// throws InputError naming `where` for a missing value or one outside the ranges above.
nlohmann::json timing_to_json(const TrajectoryTiming& t);
TrajectoryTiming timing_from_json(const nlohmann::json& j, const std::string& where);

// One phase of the motion: q and the wrist go from their start to their end
// values along smoothstep progress (constant for pregrasp and grip).
struct TrajectorySegment {
  std::string phase;          // pregrasp, reach, shape (open reach), close, grip
  double t0 = 0.0, t1 = 0.0;  // s from the start
  Eigen::VectorXd q0, q1;     // joint values at its start and end (size num_dof)
  bool wrist_moves = false;   // reach only
};

struct TimedPoint {
  double t = 0.0;  // s from the start
  std::string phase;
  Pose X_WH = Pose::Identity();  // commanded wrist pose, world frame
  Eigen::VectorXd q;                  // joint values (size num_dof)
  Eigen::VectorXd qd;                 // joint velocities [rad/s] (size num_dof)
};

struct TimedTrajectory {
  std::vector<TrajectorySegment> segments;
  std::vector<TimedPoint> points;  // sampled every sample_period (and at each segment's end), from t = 0
  double duration = 0.0;           // s
  double wrist_path_length = 0.0;  // m (plus 0.1 m per rad)
};

// The motion law both drivers follow (hardware/motion/motion.h).
using motion::smoothstep;
using motion::smoothstep_rate;
using motion::WristPathInterpolator;

// The grasp's motion under `timing`. The grasp's joint vectors must have hand.num_dof() values.
TimedTrajectory time_parametrise(const HandModel& hand, const motion::Grasp& grasp, const TrajectoryTiming& timing);

}  // namespace gengrasp::hardware
