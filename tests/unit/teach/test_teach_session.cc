// Teaching on screen (hardware/teach/teach_session.h): the edits the keys make, and that what is
// saved is what `teach` teaches again.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../expect_error.h"
#include "../sim/sim_test_util.h"
#include "core/common/error.h"
#include "hardware/teach/teach.h"
#include "hardware/teach/teach_session.h"

namespace gengrasp::hardware {
namespace {

const std::string kAssets = std::string(GENGRASP_SOURCE_DIR) + "/assets";
const std::string kScene = kAssets + "/scenes/cylinder_standing.json";
const std::string kHand = kAssets + "/hands/five_finger/five_finger.urdf";

TEST(TeachSession, StartsBesideTheObjectWithThePalmFacingIt) {
  const TeachSession s(kScene, kHand);
  const Pose X_WH = s.X_WH();
  const Eigen::Vector3d n_W = X_WH.linear() * s.structure().palm_normal_H;
  EXPECT_GT(n_W.x(), 0.99);  // the palm faces +x, towards the object
  // The palm is on the object's -x side, the hand open and above the table.
  EXPECT_LT(X_WH.translation().x(), s.settled().X_WO.translation().x());
  for (const auto& [name, X_WL] : s.link_poses()) EXPECT_GT(X_WL.translation().z(), 0.0) << name;
  // The closed posture flexes the fingers, not their spread.
  const int mcp = s.hand().dof_index("index_mcp"), spread = s.hand().dof_index("index_abduction");
  EXPECT_NEAR(s.closed()[mcp], 0.8 * s.hand().upper_limits()[mcp], 1e-9);
  EXPECT_EQ(s.closed()[spread], s.preshape()[spread]);
}

TEST(TeachSession, MovesAndTurnsInThePalmsFrameOrTheWorlds) {
  TeachSession s(kScene, kHand);
  const Pose start = s.X_WH();
  s.translate(0, 1);  // palm frame: along the wrist's own x
  EXPECT_NEAR((s.X_WH().translation() - start.translation() - start.linear().col(0) * 0.01).norm(), 0.0, 1e-12);
  s.translate(0, -1);
  EXPECT_NEAR((s.X_WH().translation() - start.translation()).norm(), 0.0, 1e-12);
  s.toggle_frame();
  EXPECT_EQ(s.frame(), TeachFrame::kWorld);
  s.translate(2, 1);  // world frame: straight up
  EXPECT_NEAR((s.X_WH().translation() - start.translation() - Eigen::Vector3d(0, 0, 0.01)).norm(), 0.0, 1e-12);
  s.rotate(2, 1);  // about the world's z, through the wrist's origin: the origin stays
  EXPECT_NEAR((s.X_WH().translation() - start.translation() - Eigen::Vector3d(0, 0, 0.01)).norm(), 0.0, 1e-12);
  const double turned = Eigen::AngleAxisd(s.X_WH().linear() * start.linear().transpose()).angle();
  EXPECT_NEAR(turned * 180 / M_PI, 5.0, 1e-9);
  s.rotate(2, -1);
  s.translate(2, -1);
  EXPECT_TRUE(s.X_WH().isApprox(start, 1e-12));
  // Steps double and halve within their range.
  for (int i = 0; i < 10; ++i) s.scale_steps(2.0);
  EXPECT_DOUBLE_EQ(s.translate_step(), s.params().max_translate_step);
  EXPECT_NEAR(s.rotate_step_deg(), 25.0, 1e-9);
  for (int i = 0; i < 20; ++i) s.scale_steps(0.5);
  EXPECT_DOUBLE_EQ(s.translate_step(), s.params().min_translate_step);
  EXPECT_THROW_MESSAGE(s.translate(3, 1), std::invalid_argument, "translate: axis 0-2");
  EXPECT_THROW_MESSAGE(s.rotate(0, 2), std::invalid_argument, "rotate: axis 0-2, sign +-1");
  EXPECT_EQ(s.edits(), 6);
}

TEST(TeachSession, ThePalmFacesAPointPicked) {
  TeachSession s(kScene, kHand);
  const Eigen::Matrix3d R = s.X_WH().linear();
  const Eigen::Vector3d p_W = s.settled().X_WO.translation() + Eigen::Vector3d(-0.03, 0.01, 0.05);
  s.face_point(p_W);
  EXPECT_TRUE(s.X_WH().linear().isApprox(R, 1e-12));  // moved, not turned
  // The palm's middle (the wrist link's first shape) sits on the palm's normal through the point.
  const HandLink& palm = s.hand().link(s.hand().wrist_link());
  const Eigen::Vector3d palm_W = s.X_WH() * palm.collision.front().X_LS.translation();
  const Eigen::Vector3d n_W = R * s.structure().palm_normal_H.normalized();
  EXPECT_NEAR((p_W - palm_W - s.params().start_clearance * n_W).norm(), 0.0, 1e-12);
  EXPECT_THROW_MESSAGE(s.face_point(Eigen::Vector3d(NAN, 0, 0)), std::invalid_argument, "must be finite");
}

TEST(TeachSession, AFingerMovesItsFlexingJointsWithinTheirLimits) {
  TeachSession s(kScene, kHand);
  ASSERT_EQ(s.selections().front().name, "finger thumb_base");
  s.select(1);  // the index finger
  EXPECT_EQ(s.selections()[static_cast<size_t>(s.selected())].name, "finger index_base");
  const int spread = s.hand().dof_index("index_abduction"), mcp = s.hand().dof_index("index_mcp");
  s.adjust(1);
  EXPECT_NEAR(s.preshape()[mcp], 0.05, 1e-12);
  EXPECT_EQ(s.preshape()[spread], 0.0);  // a finger's spread is its own selection
  for (int i = 0; i < 100; ++i) s.adjust(1);
  EXPECT_DOUBLE_EQ(s.preshape()[mcp], s.hand().upper_limits()[mcp]);
  // The closed posture is edited apart; the shown posture follows the one edited.
  s.toggle_posture();
  s.adjust(-1);
  EXPECT_NEAR(s.closed()[mcp], 0.8 * s.hand().upper_limits()[mcp] - 0.05, 1e-12);
  EXPECT_TRUE(s.shown_posture().isApprox(s.closed()));
  // A joint alone, the spread, moves alone; selection wraps around.
  s.select(-2);
  EXPECT_EQ(s.selections()[static_cast<size_t>(s.selected())].name, "joint " + s.hand().dof_names().back());
  int target = -1;
  for (size_t i = 0; i < s.selections().size(); ++i)
    if (s.selections()[i].name == "joint index_abduction") target = static_cast<int>(i);
  s.select(target - s.selected());
  ASSERT_EQ(s.selections()[static_cast<size_t>(s.selected())].name, "joint index_abduction");
  s.adjust(-1);
  EXPECT_NEAR(s.closed()[spread], -0.05, 1e-12);
  EXPECT_THROW_MESSAGE(s.set_preshape(Eigen::VectorXd::Zero(3)), InputError, "pre-shape: expected");
}

TEST(TeachSession, ClosingInPhysicsIsForgottenOnTheNextEdit) {
  TeachSession s(kScene, kHand);
  const sim::PhysicsCloseResult& c = s.close();
  EXPECT_GE(c.touching.size(), 3u);  // the starting pose wraps the standing cylinder
  ASSERT_TRUE(s.last_close().has_value());
  EXPECT_TRUE(s.shown_posture().isApprox(c.q));
  s.translate(1, 1);
  EXPECT_FALSE(s.last_close().has_value());
  EXPECT_TRUE(s.shown_posture().isApprox(s.preshape()));
}

TEST(TeachSession, WhatIsSavedIsWhatTeachTeachesAgain) {
  const std::string dir = sim::test::temp_dir("teach_session");
  TeachSession s(kScene, kHand);
  s.translate(1, 1);
  s.select(5);  // the thumb's spread
  ASSERT_EQ(s.selections()[5].name, "joint thumb_abduction");
  s.adjust(1);
  const sim::PhysicsCloseResult here = s.close();
  const std::string spec_path = dir + "/taught.json";
  { std::ofstream(spec_path) << s.spec_json("taught", dir).dump(2); }
  const TeachSpec spec = read_teach_spec(spec_path);
  EXPECT_EQ(spec.name, "taught");
  EXPECT_EQ(spec.scene, s.scene_path());
  EXPECT_TRUE(spec.X_OH.isApprox(s.X_OH(), 1e-9));
  EXPECT_TRUE(spec.approach_axis.isApprox(s.approach_axis_H(), 1e-9));
  // The spec edited again starts where it was left.
  const TeachSession again(spec);
  EXPECT_TRUE(again.X_OH().isApprox(s.X_OH(), 1e-9));
  EXPECT_TRUE(again.preshape().isApprox(s.preshape(), 1e-6));
  EXPECT_TRUE(again.closed().isApprox(s.closed(), 1e-6));
  // Teaching the saved spec closes the hand as the window did, and lifts.
  TeachOptions o;
  o.record = false;
  const TeachResult taught = teach(spec_path, "", o);
  ASSERT_EQ(taught.touching_link_names.size(), here.touching.size());
  for (size_t i = 0; i < here.touching.size(); ++i) EXPECT_EQ(taught.touching_link_names[i], here.touching[i].link);
  EXPECT_TRUE(taught.lift_success);
}

TEST(TeachSession, TriesTheLiftWithFramesToPlay) {
  TeachSession s(kScene, kHand);
  const sim::TrialOutcome o = s.try_lift(0.1);
  EXPECT_TRUE(o.lift_success);
  EXPECT_GT(o.frames.size(), 50u);  // over 10 s of trial
  EXPECT_EQ(o.snapshots.size(), 5u);
  const TrialRecord r = s.snapshot_record();
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].links.size(), static_cast<size_t>(s.hand().num_links()));
  EXPECT_EQ(r.object_faces.size(), s.object().visual.triangles.size());
}

TEST(TeachSession, RecordsTheViewsTeachingWould) {
  TeachSessionParams p;
  p.views = 2;
  const TeachSession s(kScene, kHand, {}, p);
  const std::vector<Capture> views = s.capture_views();
  ASSERT_EQ(views.size(), 2u);
  int seen = 0;
  for (const Eigen::Vector3f& q : views[0].cloud.points) seen += std::isfinite(q.x());
  EXPECT_GT(seen, 1000);
  EXPECT_THROW_MESSAGE(TeachSession(kAssets + "/scenes/no_such_scene.json", kHand), InputError, "no_such_scene.json");
}

}  // namespace
}  // namespace gengrasp::hardware
