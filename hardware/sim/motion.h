// How a grasp's motion is laid out in time, shared by the simulated trial
// (grasp_trial.h), closing in physics (physics_close.h) and the gate's timed
// trajectory (hardware/gate/timed_trajectory.h), so the simulation and a real
// controller move the hand alike: smoothstep progress within a segment, the
// wrist path by arc length, and the reach and close durations.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "hardware/sim/grasp.h"

namespace gengrasp::sim {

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

// The durations of the grasp's reach (pre-grasp -> grasp, wrist along a path
// of `path_length`) and close (grasp -> squeeze): at least min_reach_time and
// path_length / reach_speed, and close_time, each stretched to min_segment_time.
struct ReachAndClose {
  double reach = 0.0;  // s
  double close = 0.0;  // s
};
ReachAndClose reach_and_close_times(const HandModel& hand, const Grasp& grasp, double path_length, double reach_speed,
                                    double min_reach_time, double close_time, double joint_speed_fraction,
                                    double default_velocity_limit);

}  // namespace gengrasp::sim
