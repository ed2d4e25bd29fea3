#include "hardware/gate/timed_trajectory.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gengrasp::hardware {
namespace {

double rotation_angle(const Eigen::Matrix3d& R) { return std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0)); }

// Appends the samples of one segment (its start is the previous segment's end).
void sample_segment(const TrajectorySegment& seg, const WristPathInterpolator& path, const Pose& X_hold, double period,
                    TimedTrajectory& out) {
  const double T = seg.t1 - seg.t0;
  if (T <= 0) return;
  const int n = std::max(1, static_cast<int>(std::ceil(T / period - 1e-9)));
  const bool moves = seg.phase == "reach" || seg.phase == "close";
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const double s = moves ? smoothstep(f) : 1.0;
    const double rate = moves ? smoothstep_rate(f) / T : 0.0;
    TimedPoint p;
    p.t = seg.t0 + f * T;
    p.phase = seg.phase;
    p.X_W_wrist = seg.wrist_moves ? path.at(s) : X_hold;
    p.q = seg.q0 + s * (seg.q1 - seg.q0);
    p.qd = rate * (seg.q1 - seg.q0);
    out.points.push_back(std::move(p));
  }
}

}  // namespace

double smoothstep(double f) {
  f = std::clamp(f, 0.0, 1.0);
  return f * f * (3.0 - 2.0 * f);
}

double smoothstep_rate(double f) {
  f = std::clamp(f, 0.0, 1.0);
  return 6.0 * f * (1.0 - f);
}

nlohmann::json timing_to_json(const TrajectoryTiming& t) {
  return {{"pregrasp_time", t.pregrasp_time}, {"reach_speed", t.reach_speed}, {"min_reach_time", t.min_reach_time},
          {"close_time", t.close_time},       {"close_hold", t.close_hold},   {"sample_period", t.sample_period},
          {"joint_speed_fraction", t.joint_speed_fraction}, {"default_velocity_limit", t.default_velocity_limit}};
}

TrajectoryTiming timing_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "'timing' must be an object");
  TrajectoryTiming t;
  auto get = [&](const char* key, double& v, bool zero_ok) {
    if (!j.contains(key) || !j[key].is_number()) throw InputError(where, std::string("timing.") + key + " is missing");
    v = j[key].get<double>();
    if (!std::isfinite(v) || v < 0 || (!zero_ok && v == 0))
      throw InputError(where, std::string("timing.") + key + " must be a positive number");
  };
  get("pregrasp_time", t.pregrasp_time, true);
  get("reach_speed", t.reach_speed, false);
  get("min_reach_time", t.min_reach_time, false);
  get("close_time", t.close_time, false);
  get("close_hold", t.close_hold, true);
  get("sample_period", t.sample_period, false);
  // Records approved before these keys existed keep the defaults.
  if (j.contains("joint_speed_fraction")) get("joint_speed_fraction", t.joint_speed_fraction, false);
  if (j.contains("default_velocity_limit")) get("default_velocity_limit", t.default_velocity_limit, false);
  return t;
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

TimedTrajectory time_parametrise(const HandModel& hand, const sim::Grasp& grasp, const TrajectoryTiming& timing) {
  if (grasp.wrist_path.empty()) throw InputError(grasp.where, "grasp has no wrist pose");
  const int n = hand.num_dof();
  if (grasp.pregrasp.size() != n || grasp.grasp.size() != n || grasp.squeeze.size() != n)
    throw InputError(grasp.where, "grasp joint values do not match hand '" + hand.name() + "'");
  const WristPathInterpolator path(grasp.wrist_path);
  TimedTrajectory out;
  out.wrist_path_length = path.length();
  const double reach_time = std::max({timing.min_reach_time, path.length() / timing.reach_speed,
                                      sim::min_segment_time(hand, grasp.pregrasp, grasp.grasp, timing.joint_speed_fraction,
                                                            timing.default_velocity_limit)});
  const double close_time = std::max(timing.close_time, sim::min_segment_time(hand, grasp.grasp, grasp.squeeze,
                                                                             timing.joint_speed_fraction,
                                                                             timing.default_velocity_limit));
  double t = 0.0;
  auto add = [&](const char* phase, double T, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, bool wrist) {
    out.segments.push_back({phase, t, t + T, q0, q1, wrist});
    t += T;
  };
  add("pregrasp", timing.pregrasp_time, grasp.pregrasp, grasp.pregrasp, false);
  add("reach", reach_time, grasp.pregrasp, grasp.grasp, true);
  add("close", close_time, grasp.grasp, grasp.squeeze, false);
  add("grip", timing.close_hold, grasp.squeeze, grasp.squeeze, false);
  out.duration = t;

  TimedPoint start;
  start.phase = "pregrasp";
  start.X_W_wrist = grasp.wrist_path.front();
  start.q = grasp.pregrasp;
  start.qd = Eigen::VectorXd::Zero(n);
  out.points.push_back(start);
  for (const TrajectorySegment& seg : out.segments) {
    const Pose& X_hold = seg.phase == "pregrasp" ? grasp.wrist_path.front() : grasp.wrist_path.back();
    sample_segment(seg, path, X_hold, timing.sample_period, out);
  }
  return out;
}

}  // namespace gengrasp::hardware
