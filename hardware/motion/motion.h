// How a grasp's motion is laid out in time, shared by the simulated trial
// (grasp_trial.h), closing in physics (physics_close.h) and the gate's timed
// trajectory (hardware/gate/timed_trajectory.h), so the simulation and a real
// controller move the hand alike: smoothstep progress within a segment, the
// wrist path by arc length, and the reach and close durations.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::motion {

// s(f) = 3f^2 - 2f^3 of the time fraction f (clamped to [0, 1]): every segment
// starts and ends at rest, and a joint moving by dq in time T peaks at 1.5 |dq| / T.
double smoothstep(double f);
double smoothstep_rate(double f);  // ds/df = 6 f (1 - f)

// The angle [rad] of a rotation matrix.
double rotation_angle(const Eigen::Matrix3d& R);

// How far a body moved from pose a to pose b: distance [m] and turn [deg].
void motion_between(const Pose& a, const Pose& b, double* displacement, double* rotation_deg);

// The wrist path by arc length (0.1 m per radian of turning counts): pose at
// fraction s in [0, 1], slerp within a segment.
class WristPathInterpolator {
 public:
  explicit WristPathInterpolator(std::vector<Pose> poses);
  double length() const { return length_.back(); }
  Pose at(double s) const;

 private:
  std::vector<Pose> poses_;
  std::vector<double> length_;
};

// The shortest time a smoothstep segment (peak speed 1.5 |dq| / T) from q0 to
// q1 may take so that no moving joint (mimic joints through their source)
// exceeds `fraction` of its velocity limit: the URDF's <limit velocity>, or
// `default_limit` [rad/s, m/s] where the URDF gives none. The trial and the
// gate's timed trajectory both stretch their reach and close to it, so a grasp
// never moves faster than the hand allows.
double min_segment_time(const HandModel& hand, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                        double fraction, double default_limit);

// How the hand moves from the pre-grasp to the grasp. kOpenReach: the wrist
// travels the path with the fingers held at the pre-grasp shape, then the
// fingers shape to the grasp at the grasp pose (the planner's collision
// expert checks exactly this: PathCheck in core/inference/plan_params.h).
// kBlendedReach: the fingers move to the grasp shape while the wrist travels
// (the protocol before issue 16; it knocked objects over between the samples
// the planner checked).
enum class ReachStyle { kOpenReach, kBlendedReach };

// The reach a plan was checked with (PlanParams::experts.open_reach): what its trials must run.
inline ReachStyle planned_reach_style(bool open_reach) {
  return open_reach ? ReachStyle::kOpenReach : ReachStyle::kBlendedReach;
}

// The durations of the grasp's reach (wrist along a path of `path_length`),
// shape (pre-grasp -> grasp shape at the grasp pose; 0 for a blended reach)
// and close (grasp -> squeeze): the reach at least min_reach_time and
// path_length / reach_speed, the shape at least shape_time, the close at
// least close_time, each stretched to min_segment_time.
struct ReachAndClose {
  double reach = 0.0;  // s
  double shape = 0.0;  // s
  double close = 0.0;  // s
};
struct ReachTiming {
  ReachStyle style = ReachStyle::kOpenReach;
  double reach_speed = 0.15;      // m/s
  double min_reach_time = 0.5;    // s
  double shape_time = 0.4;        // s
  double close_time = 0.6;        // s
  double joint_speed_fraction = 0.9;
  double default_velocity_limit = 1.0;
};
ReachAndClose reach_and_close_times(const HandModel& hand, const Grasp& grasp, double path_length,
                                    const ReachTiming& timing);

// "open" or "blended" (and back; throws InputError naming `where` otherwise).
const char* reach_style_name(ReachStyle style);
ReachStyle parse_reach_style(const std::string& name, const std::string& where);

}  // namespace gengrasp::motion
