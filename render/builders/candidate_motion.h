// A candidate's reach-to-grasp motion as the trial runs it with the open reach
// (the default; hardware/motion/motion.h has the law the hand follows): the wrist
// moves along the trajectory's pre-grasp -> grasp poses with the fingers in
// their pre-shape, then the fingers shape to the grasp, then close to the
// squeeze. `view candidates` plays it (m); pictures can draw any moment of it.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/common/pose.h"
#include "render/builders/candidates_builder.h"

namespace gengrasp::render {

// Durations of the phases, the trial protocol's defaults (hardware/sim/trial/grasp_trial.h).
struct MotionTiming {
  double reach_speed = 0.15;    // m/s along the wrist path (0.1 m per rad of turning counts too)
  double min_reach_time = 0.5;  // s
  double shape_time = 0.4;      // s shaping the fingers at the grasp pose
  double close_time = 0.6;      // s closing from the grasp to the squeeze
};

struct MotionPose {
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd q;
  std::string phase;  // "reach", "shape", "squeeze"; "grasp" for a candidate with no trajectory
};

// Seconds from the pre-grasp to the end of the squeeze; 0 without a trajectory.
double motion_duration(const Candidate& c, const MotionTiming& timing = {});

// The hand at `t` seconds into the motion (clamped to [0, duration]). A candidate whose
// trajectory has no "grasp" waypoint stays at its grasp pose.
MotionPose pose_along_motion(const Candidate& c, double t, const MotionTiming& timing = {});

}  // namespace gengrasp::render
