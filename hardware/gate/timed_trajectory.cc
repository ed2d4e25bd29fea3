#include "hardware/gate/timed_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gengrasp::hardware {
namespace {

// Appends the samples of one segment (its start is the previous segment's end).
void sample_segment(const TrajectorySegment& seg, const WristPathInterpolator& path, const Pose& X_hold, double period,
                    TimedTrajectory& out) {
  const double T = seg.t1 - seg.t0;
  if (T <= 0) return;
  const int n = std::max(1, static_cast<int>(std::ceil(T / period - 1e-9)));
  const bool moves = seg.phase == "reach" || seg.phase == "shape" || seg.phase == "close";
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const double s = moves ? smoothstep(f) : 1.0;
    const double rate = moves ? smoothstep_rate(f) / T : 0.0;
    TimedPoint p;
    p.t = seg.t0 + f * T;
    p.phase = seg.phase;
    p.X_WH = seg.wrist_moves ? path.at(s) : X_hold;
    p.q = seg.q0 + s * (seg.q1 - seg.q0);
    p.qd = rate * (seg.q1 - seg.q0);
    out.points.push_back(std::move(p));
  }
}

}  // namespace

nlohmann::json timing_to_json(const TrajectoryTiming& t) {
  return {{"pregrasp_time", t.pregrasp_time}, {"reach_speed", t.reach_speed}, {"min_reach_time", t.min_reach_time},
          {"close_time", t.close_time},       {"close_hold", t.close_hold},   {"sample_period", t.sample_period},
          {"joint_speed_fraction", t.joint_speed_fraction}, {"default_velocity_limit", t.default_velocity_limit},
          {"reach_style", motion::reach_style_name(t.reach_style)}, {"shape_time", t.shape_time}};
}

TrajectoryTiming timing_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "'timing' must be an object");
  TrajectoryTiming t;
  // Each value within the physical range of what it is (issue 19): a pregrasp_time of 1e9 s or a
  // sample_period of 1e-8 s would run, or allocate, without end.
  auto get = [&](const char* key, double& v, double lo, double hi, bool lo_ok) {
    if (!j.contains(key) || !j[key].is_number()) throw InputError(where, std::string("timing.") + key + " is missing");
    v = j[key].get<double>();
    if (!std::isfinite(v) || v < lo || (!lo_ok && v == lo) || v > hi) {
      char range[96];
      std::snprintf(range, sizeof range, " must be in %s%g, %g]", lo_ok ? "[" : "(", lo, hi);
      throw InputError(where, std::string("timing.") + key + range);
    }
  };
  get("pregrasp_time", t.pregrasp_time, 0.0, kMaxPhaseTime, true);
  get("reach_speed", t.reach_speed, kMinReachSpeed, kMaxReachSpeed, true);
  get("min_reach_time", t.min_reach_time, 0.0, kMaxPhaseTime, false);
  get("close_time", t.close_time, 0.0, kMaxPhaseTime, false);
  get("close_hold", t.close_hold, 0.0, kMaxPhaseTime, true);
  get("sample_period", t.sample_period, kMinSamplePeriod, 1.0, true);
  // Records approved before these keys existed keep the defaults.
  if (j.contains("joint_speed_fraction")) get("joint_speed_fraction", t.joint_speed_fraction, 0.0, 100.0, false);  // over 1: the gate refuses the speeds
  if (j.contains("default_velocity_limit"))
    get("default_velocity_limit", t.default_velocity_limit, 0.0, kMaxVelocityLimit, false);
  // Records approved before the open reach existed were approved for the blended one.
  t.reach_style = motion::ReachStyle::kBlendedReach;
  if (j.contains("reach_style")) {
    if (!j["reach_style"].is_string()) throw InputError(where, "timing.reach_style must be \"open\" or \"blended\"");
    t.reach_style = motion::parse_reach_style(j["reach_style"].get<std::string>(), where);
    get("shape_time", t.shape_time, 0.0, kMaxPhaseTime, false);
  }
  return t;
}

TimedTrajectory time_parametrise(const HandModel& hand, const motion::Grasp& grasp, const TrajectoryTiming& timing) {
  if (grasp.wrist_path.empty()) throw InputError(grasp.where, "grasp has no wrist pose");
  const int n = hand.num_dof();
  if (grasp.pregrasp.size() != n || grasp.grasp.size() != n || grasp.squeeze.size() != n)
    throw InputError(grasp.where, "grasp joint values do not match hand '" + hand.name() + "'");
  const WristPathInterpolator path(grasp.wrist_path);
  TimedTrajectory out;
  out.wrist_path_length = path.length();
  const motion::ReachAndClose T = motion::reach_and_close_times(
      hand, grasp, path.length(),
      {timing.reach_style, timing.reach_speed, timing.min_reach_time, timing.shape_time, timing.close_time,
       timing.joint_speed_fraction, timing.default_velocity_limit});
  double t = 0.0;
  auto add = [&](const char* phase, double T, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, bool wrist) {
    out.segments.push_back({phase, t, t + T, q0, q1, wrist});
    t += T;
  };
  add("pregrasp", timing.pregrasp_time, grasp.pregrasp, grasp.pregrasp, false);
  if (timing.reach_style == motion::ReachStyle::kOpenReach) {
    add("reach", T.reach, grasp.pregrasp, grasp.pregrasp, true);
    add("shape", T.shape, grasp.pregrasp, grasp.grasp, false);
  } else {
    add("reach", T.reach, grasp.pregrasp, grasp.grasp, true);
  }
  add("close", T.close, grasp.grasp, grasp.squeeze, false);
  add("grip", timing.close_hold, grasp.squeeze, grasp.squeeze, false);
  out.duration = t;
  // A wrist path of kilometres or a joint crossing turns at its velocity limit: refused before
  // the points are sampled (the gate checks the workspace separately).
  if (!std::isfinite(t) || t > kMaxMotionDuration) {
    char why[128];
    std::snprintf(why, sizeof why, "the motion would take %.3g s (at most %g s)", t, kMaxMotionDuration);
    throw InputError(grasp.where, why);
  }

  TimedPoint start;
  start.phase = "pregrasp";
  start.X_WH = grasp.wrist_path.front();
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
