#include "render/builders/candidate_motion.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

namespace gengrasp::render {
namespace {

// Index of the "grasp" waypoint, -1 when absent.
int grasp_waypoint(const Candidate& c) {
  for (std::size_t i = 0; i < c.trajectory.size(); ++i)
    if (c.trajectory[i].label == "grasp") return static_cast<int>(i);
  return -1;
}

// Length of a wrist segment as the trial times it: metres plus 0.1 m per radian turned.
double segment_length(const Pose& a, const Pose& b) {
  const double turn = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return (b.translation() - a.translation()).norm() + 0.1 * turn;
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose X = Pose::Identity();
  X.translation() = (1 - s) * a.translation() + s * b.translation();
  X.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return X;
}

double reach_time(const Candidate& c, int g, const MotionTiming& t) {
  double length = 0.0;
  for (int i = 0; i < g; ++i) length += segment_length(c.trajectory[i].X_WH, c.trajectory[i + 1].X_WH);
  return std::max(t.min_reach_time, length / std::max(t.reach_speed, 1e-6));
}

}  // namespace

double motion_duration(const Candidate& c, const MotionTiming& timing) {
  const int g = grasp_waypoint(c);
  if (g < 0) return 0.0;
  const bool squeeze = g + 1 < static_cast<int>(c.trajectory.size());
  return reach_time(c, g, timing) + timing.shape_time + (squeeze ? timing.close_time : 0.0);
}

MotionPose pose_along_motion(const Candidate& c, double t, const MotionTiming& timing) {
  const int g = grasp_waypoint(c);
  if (g < 0) return {c.X_WH, c.q, "grasp"};
  const std::vector<CandidateWaypoint>& w = c.trajectory;
  const double reach = reach_time(c, g, timing);
  t = std::clamp(t, 0.0, motion_duration(c, timing));
  if (t < reach && g > 0) {
    // Along the wrist path, each segment for its share of the length.
    double total = 0.0;
    for (int i = 0; i < g; ++i) total += segment_length(w[i].X_WH, w[i + 1].X_WH);
    double along = total * t / reach;
    for (int i = 0; i < g; ++i) {
      const double l = segment_length(w[i].X_WH, w[i + 1].X_WH);
      if (along <= l || i + 1 == g) return {interpolate(w[i].X_WH, w[i + 1].X_WH, l > 0 ? std::min(1.0, along / l) : 1.0), w[0].q, "reach"};
      along -= l;
    }
  }
  t -= g > 0 ? reach : 0.0;
  if (t < timing.shape_time || g + 1 >= static_cast<int>(w.size())) {
    const double s = timing.shape_time > 0 ? std::clamp(t / timing.shape_time, 0.0, 1.0) : 1.0;
    return {w[g].X_WH, (1 - s) * w[0].q + s * w[g].q, "shape"};
  }
  t -= timing.shape_time;
  const CandidateWaypoint& last = w.back();
  const double s = timing.close_time > 0 ? std::clamp(t / timing.close_time, 0.0, 1.0) : 1.0;
  return {interpolate(w[g].X_WH, last.X_WH, s), (1 - s) * w[g].q + s * last.q, "squeeze"};
}

}  // namespace gengrasp::render
