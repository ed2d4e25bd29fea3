#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../../expect_error.h"
#include "../../mujoco_warning_check.h"
#include "core/common/error.h"
#include "core/hand/collision.h"
#include "../gate_test_util.h"
#include "hardware/gate/safety.h"
#include "hardware/gate/timed_trajectory.h"
#include "hardware/sim/trial/grasp_trial.h"

using namespace gengrasp;
using namespace gengrasp::hardware;

namespace {

motion::Grasp to_grasp(const test::TestGrasp& g) {
  motion::Grasp s;
  s.where = "test";
  s.wrist_path = {g.X_pre, g.X_grasp};
  s.pregrasp = g.pregrasp;
  s.grasp = g.grasp;
  s.squeeze = g.squeeze;
  return s;
}

}  // namespace

TEST(TimedTrajectory, DefaultsAreTheSimulatedTrialsTiming) {
  // The bridge and the simulation move the hand alike only while these agree.
  const TrajectoryTiming t;
  const sim::TrialParams p;
  EXPECT_EQ(t.pregrasp_time, p.pregrasp_time);
  EXPECT_EQ(t.reach_speed, p.reach_speed);
  EXPECT_EQ(t.min_reach_time, p.min_reach_time);
  EXPECT_EQ(t.close_time, p.close_time);
  EXPECT_EQ(t.close_hold, p.close_hold);
  EXPECT_EQ(t.reach_style, p.reach_style);
  EXPECT_EQ(t.shape_time, p.shape_time);
}

TEST(TimedTrajectory, PhasesTimesAndVelocities) {
  const HandModel& hand = test::five_finger();
  const motion::Grasp g = to_grasp(test::book_grasp(hand));
  const TrajectoryTiming timing;
  const TimedTrajectory m = time_parametrise(hand, g, timing);
  // 10 cm of straight reach at 0.15 m/s with the fingers at the pre-shape, then
  // 0.4 s shaping them to the grasp at the grasp pose (the open reach).
  const double reach = 0.10 / 0.15;
  ASSERT_EQ(m.segments.size(), 5u);
  EXPECT_EQ(m.segments[1].phase, "reach");
  EXPECT_EQ(m.segments[2].phase, "shape");
  EXPECT_NEAR(m.wrist_path_length, 0.10, 1e-9);
  EXPECT_NEAR(m.segments[1].t1 - m.segments[1].t0, reach, 1e-9);
  EXPECT_NEAR(m.segments[2].t1 - m.segments[2].t0, 0.4, 1e-9);
  EXPECT_NEAR(m.duration, 0.2 + reach + 0.4 + 0.6 + 0.3, 1e-9);
  for (const TimedPoint& p : m.points) {
    if (p.phase == "reach") {
      EXPECT_TRUE(p.q.isApprox(g.pregrasp)) << "the fingers stay open on the reach, t = " << p.t;
    }
    if (p.phase == "shape") {
      EXPECT_TRUE(p.X_WH.isApprox(g.wrist_path.back())) << "the wrist holds the grasp pose, t = " << p.t;
    }
  }
  ASSERT_GE(m.points.size(), 2u);
  EXPECT_EQ(m.points.front().t, 0.0);
  EXPECT_NEAR(m.points.back().t, m.duration, 1e-9);
  for (size_t i = 1; i < m.points.size(); ++i) {
    EXPECT_GT(m.points[i].t, m.points[i - 1].t);
    EXPECT_LE(m.points[i].t - m.points[i - 1].t, timing.sample_period + 1e-9);
  }
  EXPECT_TRUE(m.points.back().q.isApprox(g.squeeze));
  EXPECT_TRUE(m.points.back().X_WH.isApprox(g.wrist_path.back()));
  // The sampled velocities peak at 1.5 |dq| / T, the bound the gate checks.
  const int mcp = hand.dof_index("index_mcp");
  double peak_close = 0.0;
  for (const TimedPoint& p : m.points)
    if (p.phase == "close") peak_close = std::max(peak_close, std::abs(p.qd[mcp]));
  const double bound = 1.5 * std::abs(g.squeeze[mcp] - g.grasp[mcp]) / 0.6;
  EXPECT_LE(peak_close, bound + 1e-9);
  EXPECT_GT(peak_close, 0.99 * bound);
  // At rest where each segment ends.
  for (const TimedPoint& p : m.points) {
    if (std::abs(p.t - m.segments[1].t1) < 1e-9) {
      EXPECT_NEAR(p.qd.norm(), 0.0, 1e-9);
    }
  }
}

TEST(TimedTrajectory, TimingRoundTripsThroughJsonAndRejectsBadValues) {
  TrajectoryTiming t;
  t.close_time = 0.25;
  const TrajectoryTiming back = timing_from_json(timing_to_json(t), "x");
  EXPECT_EQ(back.close_time, 0.25);
  nlohmann::json bad = timing_to_json(t);
  bad["reach_speed"] = 0;
  EXPECT_THROW_MESSAGE(timing_from_json(bad, "x"), InputError, "timing.reach_speed must be in");
  bad = timing_to_json(t);
  bad.erase("close_time");
  EXPECT_THROW_MESSAGE(timing_from_json(bad, "x"), InputError, "timing.close_time is missing");
}

TEST(Safety, TheBookGraspIsSafe) {
  const HandModel& hand = test::five_finger();
  const motion::Grasp g = to_grasp(test::book_grasp(hand));
  const SafetyReport r = check_safety(hand, HandCollision(hand), g, time_parametrise(hand, g, {}));
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.peak_velocity_ratio, 0.5);  // the close: 1.0 rad in 0.6 s, 2.5 of 3 rad/s
  EXPECT_LT(r.peak_velocity_ratio, 1.0);
  EXPECT_EQ(r.peak_phase, "close");
  EXPECT_EQ(r.configurations_checked, 2 * 25);
  EXPECT_NEAR(joint_velocity_limit(hand, hand.joint_index("index_mcp"), {}), 3.0, 1e-12);
}

TEST(Safety, JointLimitVelocityLimitAndTableAreEachRefused) {
  const HandModel& hand = test::five_finger();
  const int mcp = hand.dof_index("index_mcp");
  {
    motion::Grasp g = to_grasp(test::book_grasp(hand));
    g.squeeze[mcp] = hand.upper_limits()[mcp] + 0.05;
    const SafetyReport r = check_safety(hand, HandCollision(hand), g, time_parametrise(hand, g, {}));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reason, "joint_limit");
    EXPECT_NE(r.message.find("index_mcp"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("squeeze"), std::string::npos) << r.message;
  }
  {
    motion::Grasp g = to_grasp(test::book_grasp(hand));
    TrajectoryTiming fast;
    fast.close_time = 0.1;            // 1.0 rad in 0.1 s: 15 rad/s at the peak,
    fast.joint_speed_fraction = 10.0;  // which a timing allowing 10x the limit does not stretch
    const SafetyReport r = check_safety(hand, HandCollision(hand), g, time_parametrise(hand, g, fast));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reason, "velocity_limit");
    EXPECT_NE(r.message.find("during the close"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("3.000 rad/s (URDF)"), std::string::npos) << r.message;
  }
  {
    test::TestGrasp tg = test::book_grasp(hand);
    tg.X_pre.translation().z() = 0.0;  // the reach starts in the table
    const motion::Grasp g = to_grasp(tg);
    const SafetyReport r = check_safety(hand, HandCollision(hand), g, time_parametrise(hand, g, {}));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reason, "table_collision");
    EXPECT_NE(r.message.find("during the reach at 0%"), std::string::npos) << r.message;
  }
}

TEST(Safety, DefaultVelocityLimitWhereTheUrdfGivesNone) {
  test::TempDir dir;
  std::string urdf = test::read_text(test::five_finger_urdf());
  for (size_t at = urdf.find("velocity=\"3\""); at != std::string::npos; at = urdf.find("velocity=\"3\""))
    urdf.replace(at, 12, "velocity=\"0\"");
  test::write_text(dir / "hand.urdf", urdf);
  const HandModel hand = load_hand(dir / "hand.urdf");
  SafetyParams p;
  EXPECT_EQ(joint_velocity_limit(hand, hand.joint_index("index_mcp"), p), p.default_velocity_limit);
  // The book grasp's close (2.5 rad/s), timed for a 3 rad/s default, is over the gate's 1 rad/s.
  const motion::Grasp g = to_grasp(test::book_grasp(hand));
  TrajectoryTiming timed_for_3;
  timed_for_3.default_velocity_limit = 3.0;
  const SafetyReport r = check_safety(hand, HandCollision(hand), g, time_parametrise(hand, g, timed_for_3), p);
  EXPECT_EQ(r.reason, "velocity_limit");
  EXPECT_NE(r.message.find("default, the URDF gives none"), std::string::npos) << r.message;
}

TEST(TimedTrajectory, ReachAndCloseStretchToKeepJointsWithinTheirLimits) {
  const HandModel& hand = test::five_finger();
  const motion::Grasp g = to_grasp(test::book_grasp(hand));
  TrajectoryTiming quick;
  quick.close_time = 0.1;  // would be 15 rad/s; stretched to 1.5 * 1.0 rad / (0.9 * 3 rad/s)
  const TimedTrajectory m = time_parametrise(hand, g, quick);
  const TrajectorySegment& close = m.segments[3];
  ASSERT_EQ(close.phase, "close");
  EXPECT_NEAR(close.t1 - close.t0, 1.5 * 1.0 / (0.9 * 3.0), 1e-9);
  const SafetyReport r = check_safety(hand, HandCollision(hand), g, m);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.peak_velocity_ratio, 0.9, 0.02);
  EXPECT_NEAR(motion::min_segment_time(hand, g.grasp, g.squeeze, 0.9, 1.0), close.t1 - close.t0, 1e-9);
  // The default timing is itself within the limits: nothing to stretch.
  EXPECT_NEAR(time_parametrise(hand, g, {}).segments[3].t1 - time_parametrise(hand, g, {}).segments[3].t0, 0.6, 1e-12);
}

// A record approved before the open reach existed keeps the blended motion it was approved for;
// the style round-trips through JSON.
TEST(TimedTrajectory, BlendedReachForOldRecordsAndTheStyleRoundTrips) {
  const HandModel& hand = test::five_finger();
  const motion::Grasp g = to_grasp(test::book_grasp(hand));
  nlohmann::json j = timing_to_json(TrajectoryTiming{});
  EXPECT_EQ(j["reach_style"], "open");
  EXPECT_EQ(timing_from_json(j, "t").reach_style, motion::ReachStyle::kOpenReach);
  j.erase("reach_style");
  j.erase("shape_time");
  const TrajectoryTiming old = timing_from_json(j, "t");
  EXPECT_EQ(old.reach_style, motion::ReachStyle::kBlendedReach);
  const TimedTrajectory m = time_parametrise(hand, g, old);
  ASSERT_EQ(m.segments.size(), 4u);
  EXPECT_EQ(m.segments[2].phase, "close");
  j["reach_style"] = "sideways";
  j["shape_time"] = 0.4;
  EXPECT_THROW_MESSAGE(timing_from_json(j, "t"), InputError, "reach style 'sideways'");
}
