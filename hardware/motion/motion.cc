#include "hardware/motion/motion.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace gengrasp::motion {

double smoothstep(double f) {
  f = std::clamp(f, 0.0, 1.0);
  return f * f * (3.0 - 2.0 * f);
}

double smoothstep_rate(double f) {
  f = std::clamp(f, 0.0, 1.0);
  return 6.0 * f * (1.0 - f);
}

double rotation_angle(const Eigen::Matrix3d& R) { return std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0)); }

void motion_between(const Pose& a, const Pose& b, double* displacement, double* rotation_deg) {
  *displacement = (b.translation() - a.translation()).norm();
  *rotation_deg = rotation_angle(a.rotation().transpose() * b.rotation()) * 180.0 / M_PI;
}

WristPathInterpolator::WristPathInterpolator(std::vector<Pose> poses) : poses_(std::move(poses)) {
  length_.push_back(0.0);
  for (size_t i = 1; i < poses_.size(); ++i) {
    const double d = (poses_[i].translation() - poses_[i - 1].translation()).norm() +
                     0.1 * rotation_angle(poses_[i - 1].rotation().transpose() * poses_[i].rotation());
    length_.push_back(length_.back() + d);
  }
}

Pose WristPathInterpolator::at(double s) const {
  if (poses_.size() == 1 || length() <= 0) return poses_.back();
  const double x = std::clamp(s, 0.0, 1.0) * length();
  size_t i = 1;
  while (i + 1 < poses_.size() && length_[i] < x) ++i;
  const double seg = length_[i] - length_[i - 1];
  const double t = seg > 0 ? (x - length_[i - 1]) / seg : 1.0;
  const Eigen::Quaterniond qa(poses_[i - 1].rotation()), qb(poses_[i].rotation());
  Pose X = Pose::Identity();
  X.linear() = qa.slerp(t, qb).toRotationMatrix();
  X.translation() = (1 - t) * poses_[i - 1].translation() + t * poses_[i].translation();
  return X;
}

double min_segment_time(const HandModel& hand, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                        double fraction, double default_limit) {
  double T = 0.0;
  for (int j = 0; j < hand.num_joints(); ++j) {
    const HandJoint& J = hand.joint(j);
    if (!J.moves() || J.q_source < 0) continue;
    const double dq = std::abs(J.q_multiplier * (q1[J.q_source] - q0[J.q_source]));
    const double limit = (J.velocity > 0 ? J.velocity : default_limit) * fraction;
    if (dq > 0 && limit > 0) T = std::max(T, 1.5 * dq / limit);
  }
  return T;
}

ReachAndClose reach_and_close_times(const HandModel& hand, const Grasp& grasp, double path_length,
                                    const ReachTiming& timing) {
  const double f = timing.joint_speed_fraction, v = timing.default_velocity_limit;
  const double shaping = min_segment_time(hand, grasp.pregrasp, grasp.grasp, f, v);
  ReachAndClose t;
  t.reach = std::max(timing.min_reach_time, path_length / timing.reach_speed);
  if (timing.style == ReachStyle::kOpenReach)
    t.shape = std::max(timing.shape_time, shaping);
  else
    t.reach = std::max(t.reach, shaping);
  t.close = std::max(timing.close_time, min_segment_time(hand, grasp.grasp, grasp.squeeze, f, v));
  return t;
}

const char* reach_style_name(ReachStyle style) { return style == ReachStyle::kOpenReach ? "open" : "blended"; }

ReachStyle parse_reach_style(const std::string& name, const std::string& where) {
  if (name == "open") return ReachStyle::kOpenReach;
  if (name == "blended") return ReachStyle::kBlendedReach;
  throw InputError(where, "reach style '" + name + "' is not 'open' or 'blended'");
}

}  // namespace gengrasp::motion
