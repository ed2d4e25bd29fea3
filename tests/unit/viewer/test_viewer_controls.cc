// What the viewer does with keys and picks, without a window: numbered layers,
// the help, the node nearest a pick, and the candidate review (n / p / a).
#include <gtest/gtest.h>

#include "../learning/learning_fixture.h"
#include "core/common/error.h"
#include "render/builders/test_scenes.h"
#include "render/viewer/candidate_review.h"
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
  EXPECT_EQ(review.handle({"x"}), KeyAction::kIgnored);
  EXPECT_FALSE(review.approved_rank());
  EXPECT_EQ(review.handle({"a"}), KeyAction::kQuit);
  ASSERT_TRUE(review.approved_rank());
  EXPECT_EQ(*review.approved_rank(), 3);
  EXPECT_NE(review.status().find("candidate 3 of 3: rank 3"), std::string::npos) << review.status();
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
  EXPECT_THROW(CandidateReview(review_inputs(0)), InputError);
}
