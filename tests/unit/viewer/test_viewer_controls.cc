// What the viewer does with keys and picks, without a window: numbered layers,
// the help, the node nearest a pick, and the candidate review (n / p, b, m, a / y).
#include <gtest/gtest.h>

#include "../expect_error.h"
#include "../golden_image.h"
#include "../learning/learning_fixture.h"
#include "core/common/error.h"
#include "core/hand/kinematics.h"
#include "render/builders/test_scenes.h"
#include "render/builders/candidate_motion.h"
#include "render/viewer/candidate_review.h"
#include "render/viewer/trial_player.h"
#include "render/viewer/viewer_controls.h"

using namespace gengrasp;
using namespace gengrasp::render;

namespace {

CandidateInputs review_inputs(int n) {
  CandidateInputs in;
  in.path = "/tmp/GRASPS.json";
  in.hand = load_hand(gengrasp::testing::gripper_urdf_path());
  in.cloud = gengrasp::testing::cube_view({0.4, 0.3, 0.4});
  for (int r = 0; r < n; ++r) {
    Candidate c;
    c.rank = r + 1;
    c.log_likelihood = -3.5 - r;
    c.X_WH = make_pose(Eigen::Vector3d(0.01 * r, 0, 0.07 + 0.01 * r), Eigen::Quaterniond::Identity());
    c.q = Eigen::VectorXd::Constant(in.hand.num_dof(), 0.01);
    in.candidates.push_back(c);
  }
  return in;
}

// What GRASPS.json says of a candidate: its experts, the grasp view it came from, a query term
// (prototype 7, 3.5) for every contact link of the hand.
void give_reasons(const HandModel& hand, Candidate& c) {
  c.experts = CandidateExperts{-1.25, 4.5, 12.75, 2.0, 0.0031};
  c.demonstration = "pinch";
  c.view = 2;
  c.grasp = 1;
  for (int l : hand.contact_links()) c.links.push_back({hand.links()[static_cast<std::size_t>(l)].name, 7, 3.5});
}

}  // namespace

TEST(ViewerControls, NumberKeysToggleTheSortedLayers) {
  Scene scene = make_test_scene();
  const std::vector<std::string> layers = numbered_layers(scene);
  ASSERT_EQ(layers, (std::vector<std::string>{"grid", "points"}));
  EXPECT_TRUE(toggle_numbered_layer(scene, 2));
  EXPECT_FALSE(scene.layer_visible("points"));
  EXPECT_TRUE(scene.layer_visible("grid"));
  EXPECT_TRUE(toggle_numbered_layer(scene, 2));
  EXPECT_TRUE(scene.layer_visible("points"));
  EXPECT_FALSE(toggle_numbered_layer(scene, 3));  // no third layer
  toggle_numbered_layer(scene, 1);
  toggle_numbered_layer(scene, 2);
  EXPECT_TRUE(toggle_numbered_layer(scene, 0));  // 0: everything again
  EXPECT_TRUE(scene.hidden_layers.empty());
}

TEST(ViewerControls, HelpListsKeysAndLayersWithTheirState) {
  Scene scene = make_test_scene();
  scene.set_layer_visible("grid", false);
  const std::string help = help_text(scene, {{"n / p", "next / previous candidate"}});
  EXPECT_NE(help.find("next / previous candidate"), std::string::npos) << help;
  EXPECT_NE(help.find("shift+click"), std::string::npos) << help;
  EXPECT_NE(help.find("1 [ ] grid"), std::string::npos) << help;
  EXPECT_NE(help.find("2 [x] points"), std::string::npos) << help;
  EXPECT_LT(help.find("next / previous"), help.find("rotate"));  // the app's keys first
}

TEST(ViewerControls, APickNamesTheNearestDrawnNode) {
  const DrawList list = flatten(make_test_scene());
  // The sphere's centre is at (-0.09, 0.08, 0.06), radius 0.06: a point on its top.
  const PickEvent top = nearest_node(list, Eigen::Vector3d(-0.09, 0.08, 0.12));
  EXPECT_EQ(top.node, "world/sphere");
  EXPECT_LT(top.distance, 0.005);
  const PickEvent box = nearest_node(list, Eigen::Vector3d(0.08, -0.09, 0.05));
  EXPECT_EQ(box.node, "world/box");
  EXPECT_NE(describe_pick(top).find("node 'world/sphere'"), std::string::npos) << describe_pick(top);
  EXPECT_EQ(nearest_node(DrawList{}, Eigen::Vector3d::Zero()).node, "");
}

TEST(CandidateReview, StepsWrapAroundAndApproveTheShownRank) {
  CandidateReview review(review_inputs(3));
  EXPECT_EQ(review.current().rank, 1);
  EXPECT_EQ(review.handle({"n"}), KeyAction::kHandled);
  EXPECT_EQ(review.current().rank, 2);
  EXPECT_EQ(review.handle({"p"}), KeyAction::kHandled);
  EXPECT_EQ(review.handle({"p"}), KeyAction::kHandled);  // wraps to the last
  EXPECT_EQ(review.current().rank, 3);
  EXPECT_EQ(review.handle({"z"}), KeyAction::kIgnored);
  EXPECT_FALSE(review.approved_rank());
  EXPECT_NE(review.status().find("candidate 3 of 3: rank 3"), std::string::npos) << review.status();
  // a asks, y confirms; without an approver the rank is only chosen.
  EXPECT_EQ(review.handle({"a"}), KeyAction::kHandled);
  EXPECT_TRUE(review.awaiting_confirmation());
  EXPECT_NE(review.status().find("approve rank 3 of GRASPS.json? y"), std::string::npos) << review.status();
  EXPECT_FALSE(review.approved_rank());
  EXPECT_EQ(review.handle({"y"}), KeyAction::kQuit);
  ASSERT_TRUE(review.approved_rank());
  EXPECT_EQ(*review.approved_rank(), 3);
}

TEST(CandidateReview, AnyOtherKeyCancelsTheApprovalAsked) {
  CandidateReview review(review_inputs(3));
  EXPECT_EQ(review.handle({"a"}), KeyAction::kHandled);
  EXPECT_EQ(review.handle({"n"}), KeyAction::kHandled);  // cancels, does not step
  EXPECT_FALSE(review.awaiting_confirmation());
  EXPECT_EQ(review.current().rank, 1);
  EXPECT_FALSE(review.approved_rank());
  EXPECT_NE(review.status().find("approval cancelled"), std::string::npos) << review.status();
  EXPECT_EQ(review.handle({"y"}), KeyAction::kIgnored);  // y without a question does nothing
  EXPECT_FALSE(review.approved_rank());
}

TEST(CandidateReview, TheApproverDecidesAndARefusalKeepsTheWindowOpen) {
  CandidateReview review(review_inputs(3));
  std::vector<int> asked;
  bool allow = false;
  review.set_approver([&](int rank) {
    asked.push_back(rank);
    return allow ? ApprovalOutcome{true, "approved rank " + std::to_string(rank)}
                 : ApprovalOutcome{false, "GRASPS.json: refused (unsafe): the hand enters the table"};
  });
  review.next();
  review.handle({"a"});
  EXPECT_EQ(review.handle({"y"}), KeyAction::kHandled);  // refused: stays open
  EXPECT_FALSE(review.approved_rank());
  EXPECT_NE(review.status().find("refused (unsafe)"), std::string::npos) << review.status();
  EXPECT_EQ(review.status().find("[approved"), std::string::npos) << review.status();
  allow = true;
  review.handle({"a"});
  EXPECT_EQ(review.handle({"Return"}), KeyAction::kQuit);
  EXPECT_EQ(asked, (std::vector<int>{2, 2}));
  ASSERT_TRUE(review.approved_rank());
  EXPECT_EQ(*review.approved_rank(), 2);
}

TEST(CandidateReview, XExecutesOnlyWhatWasApprovedAndTheWindowStaysOpenForIt) {
  CandidateReview review(review_inputs(3));
  std::vector<int> executed;
  review.set_approver([](int rank) { return ApprovalOutcome{true, "approved rank " + std::to_string(rank)}; });
  review.set_executor([&](int rank) {
    executed.push_back(rank);
    return ApprovalOutcome{true, "lift SUCCESS"};
  });
  EXPECT_EQ(review.handle({"x"}), KeyAction::kHandled);  // nothing approved yet: refused, said why
  EXPECT_TRUE(executed.empty());
  EXPECT_NE(review.status().find("nothing approved to execute"), std::string::npos) << review.status();
  review.handle({"n"});
  review.handle({"n"});
  review.handle({"a"});
  EXPECT_EQ(review.handle({"y"}), KeyAction::kHandled);  // approved, and open for x
  review.handle({"p"});                                   // showing another does not change what runs
  EXPECT_EQ(review.handle({"x"}), KeyAction::kHandled);
  EXPECT_EQ(executed, (std::vector<int>{3}));
  EXPECT_NE(review.status().find("lift SUCCESS"), std::string::npos) << review.status();
  // Without an executor: said so.
  CandidateReview plain(review_inputs(2));
  plain.set_approver([](int) { return ApprovalOutcome{true, "approved"}; });
  plain.handle({"a"});
  EXPECT_EQ(plain.handle({"y"}), KeyAction::kQuit);
  EXPECT_FALSE(plain.execute());
  EXPECT_NE(plain.approval_message().find("no driver"), std::string::npos);
}

TEST(CandidateReview, TheBreakdownGivesTheExpertsLinksOriginAndContacts) {
  CandidateInputs in = review_inputs(2);
  Candidate& c = in.candidates[0];
  give_reasons(in.hand, c);
  c.seed_link = in.hand.links()[static_cast<std::size_t>(in.hand.contact_links().front())].name;
  CandidateReview review(in);
  const std::vector<std::string> lines = review.breakdown_lines();
  ASSERT_GE(lines.size(), 3u + c.links.size());
  EXPECT_EQ(lines[0], "log L -3.50: query 12.75 (exponent 2.00), hand config 4.50, collision -1.25");
  EXPECT_EQ(lines[1], "deepest penetration 3.1 mm");
  EXPECT_EQ(lines[2], "from pinch, view 2, grasp 1; generated from " + c.seed_link);
  EXPECT_EQ(lines[3].rfind("  " + c.links[0].link + ": log query 3.50, prototype 7", 0), 0u) << lines[3];
  // The legend carries the breakdown, b hides it (and the contact points with it).
  const Picture with = review.picture();
  auto has_line = [](const Picture& p, const std::string& text) {
    for (const LegendLine& l : p.legend)
      if (l.text == text) return true;
    return false;
  };
  EXPECT_TRUE(has_line(with, lines[0]));
  EXPECT_EQ(review.handle({"b"}), KeyAction::kHandled);
  const Picture without = review.picture();
  EXPECT_FALSE(has_line(without, lines[0]));
  EXPECT_EQ(without.scene.root.find("contacts"), nullptr);
  // The second candidate has no reasons in the file: said so, nothing invented.
  review.handle({"b"});
  review.next();
  EXPECT_EQ(review.breakdown_lines(), (std::vector<std::string>{"no expert terms in the file"}));
}

TEST(CandidateReview, TheMotionPlaysReachThenShapeThenSqueezeAndLoops) {
  CandidateInputs in = review_inputs(1);
  Candidate& c = in.candidates[0];
  const Eigen::VectorXd open = Eigen::VectorXd::Constant(in.hand.num_dof(), 0.0);
  const Eigen::VectorXd shut = Eigen::VectorXd::Constant(in.hand.num_dof(), 0.02);
  Pose X_pre = c.X_WH;
  X_pre.translation().z() += 0.15;  // 15 cm above: 1 s at 0.15 m/s
  c.trajectory = {{"pregrasp", X_pre, open}, {"grasp", c.X_WH, c.q}, {"squeeze", c.X_WH, shut}};
  const MotionTiming timing;
  EXPECT_NEAR(motion_duration(c, timing), 1.0 + 0.4 + 0.6, 1e-9);
  const MotionPose half = pose_along_motion(c, 0.5, timing);
  EXPECT_EQ(half.phase, "reach");
  EXPECT_NEAR(half.X_WH.translation().z(), c.X_WH.translation().z() + 0.075, 1e-9);
  EXPECT_TRUE(half.q.isApprox(open));  // the fingers keep the pre-shape on the reach
  const MotionPose shaping = pose_along_motion(c, 1.2, timing);
  EXPECT_EQ(shaping.phase, "shape");
  EXPECT_TRUE(shaping.X_WH.isApprox(c.X_WH));
  EXPECT_TRUE(shaping.q.isApprox(0.5 * (open + c.q)));
  const MotionPose end = pose_along_motion(c, 5.0, timing);  // clamped
  EXPECT_EQ(end.phase, "squeeze");
  EXPECT_TRUE(end.q.isApprox(shut));

  CandidateReview review(in);
  EXPECT_FALSE(review.tick(0.1));  // off: nothing moves
  EXPECT_EQ(review.handle({"m"}), KeyAction::kHandled);
  EXPECT_TRUE(review.tick(0.5));
  EXPECT_NEAR(review.motion_time(), 0.5, 1e-12);
  const Node* shown = review.picture().scene.root.find("shown");
  ASSERT_NE(shown, nullptr);
  // The hand is drawn where the motion has it (7.5 cm above the grasp).
  ASSERT_EQ(shown->children.at(0).children.size(), 1u);
  const Node* hand = &shown->children[0].children[0];  // the hand node, at the wrist
  EXPECT_NEAR(hand->X_PN.translation().z(), c.X_WH.translation().z() + 0.075, 1e-9);
  EXPECT_TRUE(review.tick(2.5));  // past the end and the pause (2 + 0.8 s): it plays again
  EXPECT_NEAR(review.motion_time(), 3.0 - 2.8, 1e-9);
  review.handle({"m"});
  EXPECT_FALSE(review.tick(0.1));
}

TEST(CandidateReview, ShowsOneCandidateOpaqueAndTheOthersAsGhosts) {
  CandidateReview review(review_inputs(4));
  review.next();
  const Picture pic = review.picture();
  const Node* shown = pic.scene.root.find("shown");
  const Node* others = pic.scene.root.find("others");
  ASSERT_TRUE(shown && others);
  ASSERT_EQ(shown->children.size(), 1u);
  EXPECT_EQ(shown->children[0].name, "candidate_2");
  EXPECT_EQ(others->children.size(), 3u);
  EXPECT_EQ(pic.scene.layers(), (std::vector<std::string>{"cloud", "others", "shown"}));
  // Every candidate is in the frame, whichever is shown.
  CandidateReview other(review_inputs(4));
  EXPECT_TRUE(other.picture().focus.isApprox(pic.focus));
}

TEST(CandidateReview, RefusesAFileWithoutCandidates) {
  EXPECT_THROW_MESSAGE(CandidateReview(review_inputs(0)), InputError, "has no candidate to review");
}

// The review's picture as the window shows it, rendered headless: the breakdown panel (legend
// lines and contact points) and the shown hand half-way along its reach.
TEST(CandidateReview, TheBreakdownAndTheMotionMatchTheGolden) {
  CandidateInputs in = review_inputs(3);
  Candidate& c = in.candidates[0];
  give_reasons(in.hand, c);
  Pose X_pre = c.X_WH;
  X_pre.translation().z() += 0.15;
  c.trajectory = {{"pregrasp", X_pre, Eigen::VectorXd::Zero(in.hand.num_dof())},
                  {"grasp", c.X_WH, c.q},
                  {"squeeze", c.X_WH, 2 * c.q}};
  CandidateReview review(in);
  gengrasp::testing::expect_matches_golden(gengrasp::testing::render_picture(review.picture(), 480, 360),
                                           "view_candidates_breakdown");
  review.handle({"m"});
  review.tick(0.5);
  gengrasp::testing::expect_matches_golden(gengrasp::testing::render_picture(review.picture(), 480, 360),
                                           "view_candidates_motion");
}

namespace {

// A trial of the gripper: 21 frames 0.1 s apart, the object rising from frame 10.
TrialInputs player_inputs() {
  TrialInputs in;
  in.hand = load_hand(gengrasp::testing::gripper_urdf_path());
  TrialRecord& r = in.record;
  r.path = "/tmp/TRIAL.json";
  r.object_name = "cube";
  const double h = 0.03;
  for (int i = 0; i < 8; ++i) r.object_vertices.push_back({(i & 1 ? h : -h), (i & 2 ? h : -h), (i & 4 ? 2 * h : 0.0)});
  r.object_faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  HandWorkspace ws = make_workspace(in.hand);
  for (int i = 0; i <= 20; ++i) {
    TrialSnapshot s;
    s.moment = i < 10 ? "reach" : "lift";
    s.time = 0.1 * i;
    const double rise = i < 10 ? 0.0 : 0.01 * (i - 10);
    s.X_WO = make_pose(0, 0, rise, 1, 0, 0, 0);
    s.X_WH = make_pose(0, 0, 0.12 + rise, 1, 0, 0, 0);
    forward_kinematics(in.hand, s.X_WH, Eigen::VectorXd::Constant(in.hand.num_dof(), 0.01), ws);
    for (int l = 0; l < in.hand.num_links(); ++l) s.links.emplace_back(in.hand.link(l).name, ws.X_WL[l]);
    if (i >= 10) s.forces = {{Eigen::Vector3d(h, 0, h + rise), Eigen::Vector3d(-3, 0, 2)}, {Eigen::Vector3d(-h, 0, h + rise), Eigen::Vector3d(3, 0, 2)}};
    r.snapshots.push_back(s);  // (the moments are not what the player shows)
    r.frames.push_back(s);
  }
  return in;
}

}  // namespace

TEST(TrialPlayer, PlaysStepsSeeksAndStopsAtTheEnd) {
  TrialPlayer player(player_inputs());
  EXPECT_EQ(player.frame_count(), 21u);
  EXPECT_FALSE(player.playing());
  EXPECT_FALSE(player.tick(0.5));  // paused: nothing moves
  EXPECT_EQ(player.handle({"space"}), KeyAction::kHandled);
  EXPECT_TRUE(player.playing());
  EXPECT_TRUE(player.tick(0.35));
  EXPECT_EQ(player.frame(), 3u);  // the last frame at or before 0.35 s
  player.handle({"bracketright"});  // twice as fast
  EXPECT_TRUE(player.tick(0.1));
  EXPECT_EQ(player.frame(), 5u);
  EXPECT_TRUE(player.tick(10.0));  // past the end: stops on the last frame
  EXPECT_EQ(player.frame(), 20u);
  EXPECT_FALSE(player.playing());
  player.handle({"Home"});
  EXPECT_EQ(player.frame(), 0u);
  player.handle({"Right"});
  player.handle({"period"});
  EXPECT_EQ(player.frame(), 2u);
  player.handle({"Left"});
  EXPECT_EQ(player.frame(), 1u);
  player.handle({"Next"});  // PageDown: a second on
  EXPECT_EQ(player.frame(), 11u);
  EXPECT_NEAR(player.time(), 1.1, 1e-9);
  player.handle({"Prior"});
  EXPECT_EQ(player.frame(), 1u);
  player.handle({"End"});
  EXPECT_EQ(player.frame(), 20u);
  EXPECT_EQ(player.handle({"x"}), KeyAction::kIgnored);
  EXPECT_EQ(player.status(), "frame 21 of 21: lift at 2.00 s");
  const std::string bar = player.slider();
  EXPECT_EQ(bar.rfind("|", 0), 0u);
  EXPECT_NE(bar.find(">| 2.00 / 2.00 s"), std::string::npos) << bar;
  EXPECT_NE(bar.find("paused"), std::string::npos) << bar;
}

TEST(TrialPlayer, DrawsTheFrameWithItsContactForcesAndRefusesARecordWithoutFrames) {
  TrialPlayer player(player_inputs());
  player.seek(1.5);
  const Picture pic = player.picture();
  const Node* forces = pic.scene.root.find("forces");
  ASSERT_NE(forces, nullptr);
  int arrows = 0;
  for (const Geometry& g : forces->geometry) arrows += std::holds_alternative<Arrow>(g);
  EXPECT_EQ(arrows, 2);
  const Node* object = pic.scene.root.find("object");
  ASSERT_NE(object, nullptr);
  EXPECT_NEAR(object->X_PN.translation().z(), 0.05, 1e-9);  // frame 15: risen 5 cm
  bool said = false;
  for (const LegendLine& l : pic.legend) said = said || l.text == "t = 1.50 s of 2.00, lift, 2 contacts, 7.2 N on the object";
  EXPECT_TRUE(said);
  // The camera stays still: every frame is framed alike.
  player.seek(0.0);
  EXPECT_TRUE(player.picture().focus.isApprox(pic.focus));
  gengrasp::testing::expect_matches_golden(gengrasp::testing::render_picture(pic, 800, 600), "view_trial_player");

  TrialInputs none = player_inputs();
  none.record.frames.clear();
  EXPECT_THROW_MESSAGE(TrialPlayer{std::move(none)}, InputError, "has no frames to play");
}
