#include "hardware/gate/safety.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/hand/kinematics.h"

namespace gengrasp::hardware {
namespace {

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

const char* unit_of(const HandJoint& joint) { return joint.type == JointType::kPrismatic ? "m" : "rad"; }

// Value of moving joint `joint` for actuated values q (mimics through their source).
double joint_value(const HandJoint& joint, const Eigen::VectorXd& q) {
  return joint.q_multiplier * q[joint.q_source] + joint.q_offset;
}

bool check_joint_limits(const HandModel& hand, const motion::Grasp& grasp, const SafetyParams& p, SafetyReport& r) {
  const std::pair<const char*, const Eigen::VectorXd*> configs[] = {
      {"pre-grasp", &grasp.pregrasp}, {"grasp", &grasp.grasp}, {"squeeze", &grasp.squeeze}};
  for (const auto& [label, q] : configs) {
    for (const HandJoint& joint : hand.joints()) {
      if (!joint.moves() || joint.q_source < 0) continue;
      const double v = joint_value(joint, *q);
      const bool below = std::isfinite(joint.lower) && v < joint.lower - p.limit_tolerance;
      const bool above = std::isfinite(joint.upper) && v > joint.upper + p.limit_tolerance;
      if (!std::isfinite(v) || below || above) {
        r.ok = false;
        r.reason = "joint_limit";
        r.message = "joint limit: joint '" + joint.name + "' = " + fmt("%.4f", v) + " " + unit_of(joint) + " at the " +
                    label + " is outside its limits [" + fmt("%.4f, %.4f", joint.lower, joint.upper) + "] " +
                    unit_of(joint);
        return false;
      }
    }
  }
  return true;
}

bool check_velocities(const HandModel& hand, const TimedTrajectory& motion, const SafetyParams& p, SafetyReport& r) {
  for (const TrajectorySegment& seg : motion.segments) {
    const double T = seg.t1 - seg.t0;
    if (T <= 0) continue;
    for (int j = 0; j < hand.num_joints(); ++j) {
      const HandJoint& joint = hand.joint(j);
      if (!joint.moves() || joint.q_source < 0) continue;
      // Peak of |d/dt (v0 + s(f) dv)| = 1.5 |dv| / T (smoothstep, timed_trajectory.h).
      const double dv = joint_value(joint, seg.q1) - joint_value(joint, seg.q0);
      const double peak = 1.5 * std::abs(dv) / T;
      const double limit = joint_velocity_limit(hand, j, p) * p.velocity_scale;
      const double ratio = limit > 0 ? peak / limit : (peak > 0 ? HUGE_VAL : 0.0);
      if (ratio > r.peak_velocity_ratio) {
        r.peak_velocity_ratio = ratio;
        r.peak_joint = joint.name;
        r.peak_phase = seg.phase;
      }
      if (ratio > 1.0 + 1e-9 && r.ok) {
        r.ok = false;
        r.reason = "velocity_limit";
        const char* source = joint.velocity > 0 ? "URDF" : "default, the URDF gives none";
        r.message = "velocity limit: joint '" + joint.name + "' would move at " + fmt("%.3f", peak) + " " +
                    unit_of(joint) + "/s during the " + seg.phase + fmt(" (%.3f s)", T) + ", above its limit " +
                    fmt("%.3f", limit) + " " + unit_of(joint) + "/s (" + source + ")";
      }
    }
  }
  for (size_t i = 1; i < motion.points.size(); ++i) {
    const double dt = motion.points[i].t - motion.points[i - 1].t;
    if (dt <= 0) continue;
    const double d = (motion.points[i].X_WH.translation() - motion.points[i - 1].X_WH.translation()).norm();
    r.peak_wrist_speed = std::max(r.peak_wrist_speed, d / dt);
  }
  return r.ok;
}

bool check_table(const HandModel& hand, const HandCollision& collision, const motion::Grasp& grasp, const SafetyParams& p,
                 SafetyReport& r) {
  const WristPathInterpolator path(grasp.wrist_path);
  HandWorkspace ws = make_workspace(hand);
  const int S = std::max(1, p.path_samples);
  const double height = p.table_height + p.table_clearance;
  // A fitted table: its frame P (z along the normal, origin on the plane) from the world.
  Pose X_PW = Pose::Identity();
  if (p.table_plane) {
    const Eigen::Vector3d n = p.table_plane->head<3>().normalized();
    Pose X_WP = Pose::Identity();
    X_WP.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
    X_WP.translation() = -(*p.table_plane)[3] / p.table_plane->head<3>().norm() * n;
    X_PW = X_WP.inverse();
  }
  for (const char* phase : {"reach", "close"}) {
    const bool reach = phase[0] == 'r';
    for (int k = 0; k <= S; ++k) {
      const double s = static_cast<double>(k) / S;
      const Pose X = reach ? path.at(s) : grasp.wrist_path.back();
      const Eigen::VectorXd q = reach ? Eigen::VectorXd(grasp.pregrasp + s * (grasp.grasp - grasp.pregrasp))
                                      : Eigen::VectorXd(grasp.grasp + s * (grasp.squeeze - grasp.grasp));
      forward_kinematics(hand, X, q, ws);
      ++r.configurations_checked;
      std::vector<int> links;
      const bool hit = p.table_plane ? collision.table_collision(ws, X_PW, p.table_clearance, &links)
                                     : collision.table_collision(ws, height, &links);
      if (!hit) continue;
      std::string names;
      for (int l : links) names += (names.empty() ? "'" : ", '") + hand.link(l).name + "'";
      r.ok = false;
      r.reason = "table_collision";
      const bool many = links.size() > 1;
      r.message = std::string("table: link") + (many ? "s " : " ") + names + (many ? " come" : " comes") +
                  fmt(" within %.1f mm of the table top", p.table_clearance * 1e3) +
                  (p.table_plane ? fmt(" (the table plane %.3f x %+.3f y %+.3f z", (*p.table_plane)[0],
                                       (*p.table_plane)[1], (*p.table_plane)[2]) +
                                       fmt(" %+.3f = 0)", (*p.table_plane)[3])
                                 : fmt(" (z = %.3f m)", p.table_height)) +
                  " during the " + phase + fmt(" at %.0f%% of the way", 100.0 * s);
      return false;
    }
  }
  return true;
}

}  // namespace

double joint_velocity_limit(const HandModel& hand, int joint, const SafetyParams& params) {
  const HandJoint& j = hand.joint(joint);
  return j.velocity > 0 ? j.velocity : params.default_velocity_limit;
}

namespace {

bool check_workspace(const TimedTrajectory& motion, const SafetyParams& p, SafetyReport& r) {
  for (const TimedPoint& pt : motion.points) {
    const Eigen::Vector3d w = pt.X_WH.translation();
    if ((w.array() >= p.workspace_min.array()).all() && (w.array() <= p.workspace_max.array()).all()) continue;
    r.ok = false;
    r.reason = "workspace";
    r.message = fmt("the wrist reaches (%.3f, %.3f, %.3f) m", w.x(), w.y(), w.z()) + " at t = " +
                fmt("%.2f s (", pt.t) + pt.phase +
                fmt("), outside the workspace [%.2f, %.2f] x", p.workspace_min.x(), p.workspace_max.x()) +
                fmt(" [%.2f, %.2f] x", p.workspace_min.y(), p.workspace_max.y()) +
                fmt(" [%.2f, %.2f] m", p.workspace_min.z(), p.workspace_max.z());
    return false;
  }
  return true;
}

}  // namespace

SafetyReport check_safety(const HandModel& hand, const HandCollision& collision, const motion::Grasp& grasp,
                          const TimedTrajectory& motion, const SafetyParams& params) {
  SafetyReport r;
  if (!check_workspace(motion, params, r)) return r;
  if (!check_joint_limits(hand, grasp, params, r)) return r;
  if (!check_velocities(hand, motion, params, r)) return r;
  check_table(hand, collision, grasp, params, r);
  return r;
}

nlohmann::json safety_json(const SafetyReport& r) {
  nlohmann::json j = {{"ok", r.ok},
                      {"peak_velocity_ratio", r.peak_velocity_ratio},
                      {"peak_joint", r.peak_joint},
                      {"peak_phase", r.peak_phase},
                      {"peak_wrist_speed_m_s", r.peak_wrist_speed},
                      {"table_configurations_checked", r.configurations_checked}};
  if (!r.ok) {
    j["reason"] = r.reason;
    j["message"] = r.message;
  }
  return j;
}

}  // namespace gengrasp::hardware
