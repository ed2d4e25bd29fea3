#include <gtest/gtest.h>

#include <algorithm>

#include <set>

#include "../expect_error.h"
#include "../learning/learning_fixture.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/density/object_view_model.h"
#include "core/hand/kinematics.h"
#include "core/inference/grasp_io.h"
#include "core/inference/planner.h"
#include "core/inference/query_density.h"

using namespace gengrasp;
using namespace gengrasp::testing;

namespace {

PlanParams small_params() {
  PlanParams p;
  p.query.kernels = 1000;
  p.initial_grasps = 2000;
  p.annealing.steps = 100;
  p.annealing.selection_steps = {1, 20};
  p.threads = 2;
  p.seed = 5;
  return p;
}

struct World {
  LearningWorld learn = make_learning_world(2);
  GraspModel model = learn_grasp_model_from_views(learn.hand, learn.demos, learn.views, gripper_params("A4"));
  PointCloud test_view = cube_on_table_view({0.4, 0.3, 0.4});
};

World& world() {
  static World w;
  return w;
}

}  // namespace

TEST(Planner, NormalisedLikelihoodFollowsEq36) {
  // log ||L|| = log L_W + log L_C + (N_max / N_gm) log L_Q: -1 - 2 + (4 / 2)(-3) = -9.
  EXPECT_DOUBLE_EQ(normalised_log_likelihood(-1, -2, -3, 4, 2), -9.0);
  EXPECT_DOUBLE_EQ(normalised_log_likelihood(0, 0, -3, 3, 3), -3.0);
  ExpertParams e;
  EXPECT_DOUBLE_EQ(log_collision_expert(0.0, e), 0.0);
  EXPECT_NEAR(log_collision_expert(e.collision_scale, e), -e.collision_weight * (std::exp(1.0) - 1.0), 1e-12);
  EXPECT_LT(log_collision_expert(0.01, e), log_collision_expert(0.005, e));
}

TEST(Planner, QueryDensitiesPeakAtTheDemonstratedLinkPoses) {
  World& w = world();
  PlanParams p = small_params();
  const PointCloud cube = cube_view({0.4, 0.3, 0.4});
  const SurfaceFeatures f = compute_features(cube, cube.viewpoint(), {});
  const SurfaceLookup lookup(f, p.distance);
  const ObjectViewModel test = build_object_view_model(f);
  const auto qds = build_query_densities(w.model, test, lookup, p);
  ASSERT_EQ(qds.size(), w.model.prototypes.size());
  // Grasp 0's finger poses in the training pose, on the same object and view.
  HandWorkspace ws = make_workspace(w.learn.hand);
  Eigen::VectorXd q(2);
  q << 0.01, 0.01;
  forward_kinematics(w.learn.hand, w.learn.demos[0].grasp().X_WH, q, ws);
  int checked = 0;
  for (const auto& gv : w.model.grasp_views) {
    // Grasp 0 seen from the test camera: the contacts this view shows.
    if (gv.grasp != 0 || gv.view != 0) continue;
    for (size_t k = 0; k < gv.links.size(); ++k) {
      const QueryDensity& qd = qds[static_cast<size_t>(gv.prototypes[k])];
      if (qd.empty() || w.learn.hand.link(gv.links[k]).name == "palm") continue;
      const Pose& X = ws.X_WL[static_cast<size_t>(gv.links[k])];
      const Eigen::Quaterniond r(X.rotation());
      const double at = qd.density.log_pdf_pose(X.translation(), r);
      const double away = qd.density.log_pdf_pose(X.translation() + Eigen::Vector3d(0, 0, 0.1), r);
      EXPECT_GT(at, away);
      // The demonstrated pose is among the densest places: above the median kernel's density.
      std::vector<double> at_kernels;
      for (size_t i = 0; i < qd.density.size(); i += 10)
        at_kernels.push_back(qd.density.log_pdf_pose(qd.density.position(i), qd.density.orientation(i)));
      std::nth_element(at_kernels.begin(), at_kernels.begin() + at_kernels.size() / 2, at_kernels.end());
      EXPECT_GT(at, at_kernels[at_kernels.size() / 2]);
      ++checked;
    }
  }
  EXPECT_GE(checked, 1);
}

TEST(Planner, BestGraspLiesCloseToADemonstratedOne) {
  World& w = world();
  const PlanParams p = small_params();
  const PlanResult r = plan_grasps(w.model, w.learn.hand, w.test_view, p);
  ASSERT_FALSE(r.candidates.empty());
  const RankedGrasp& best = r.candidates[0];
  // The cube is symmetric: any demonstrated grasp turned by a quarter turn about
  // z fits it, and grasps from the side put a finger through the table. The
  // palm must sit on the cube's top, pointing down.
  EXPECT_NEAR(best.X_WH.translation().x(), 0.0, 0.015);
  EXPECT_NEAR(best.X_WH.translation().y(), 0.0, 0.015);
  EXPECT_NEAR(best.X_WH.translation().z(), 0.07, 0.015);
  EXPECT_GT(std::abs(best.X_WH.linear().col(2).z()), 0.9);
  for (const auto& c : r.candidates) {
    EXPECT_TRUE(within_limits(w.learn.hand, c.q, 1e-12));
    for (const auto& t : c.trajectory) EXPECT_TRUE(within_limits(w.learn.hand, t.q, 1e-12));
  }
  for (size_t i = 1; i < r.candidates.size(); ++i)
    EXPECT_GE(r.candidates[i - 1].log_likelihood, r.candidates[i].log_likelihood);
  EXPECT_EQ(r.candidates[0].trajectory.size(), 3u);
}

TEST(Planner, PenetratingGraspRanksBelowTheSameGraspMovedClear) {
  World& w = world();
  const PlanParams p = small_params();
  const PointCloud cube = cube_view({0.4, 0.3, 0.4});
  const SurfaceFeatures f = compute_features(cube, cube.viewpoint(), {});
  const SurfaceLookup lookup(f, p.distance);
  const auto qds = build_query_densities(w.model, build_object_view_model(f), lookup, p);
  SeenObject in;  // the points the collision expert sees
  for (const auto& pt : cube.points) in.object_points.push_back(pt.cast<double>());
  Eigen::VectorXd q(2);
  q << 0.01, 0.01;
  const Pose clear = w.learn.demos[0].grasp().X_WH;
  Pose inside = clear;
  inside.translation().z() -= 0.012;  // the palm pushed 12 mm into the cube's top
  const RankedGrasp a = evaluate_grasp(w.model, w.learn.hand, qds, in, p, 0, clear, q);
  const RankedGrasp b = evaluate_grasp(w.model, w.learn.hand, qds, in, p, 0, inside, q);
  EXPECT_LT(a.max_penetration, 0.003);
  EXPECT_GT(b.max_penetration, 0.008);
  EXPECT_LT(b.log_collision, a.log_collision);
  EXPECT_LT(b.log_likelihood, a.log_likelihood);
}

TEST(Planner, SameSeedSameListWhateverTheThreads) {
  World& w = world();
  PlanParams p1 = small_params(), p2 = small_params();
  p1.threads = 1;
  p2.threads = 2;
  p1.initial_grasps = p2.initial_grasps = 600;
  p1.annealing.steps = p2.annealing.steps = 40;
  const PlanResult a = plan_grasps(w.model, w.learn.hand, w.test_view, p1);
  const PlanResult b = plan_grasps(w.model, w.learn.hand, w.test_view, p2);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  const PlanSources src;
  nlohmann::json ja = grasps_to_json(a, w.model, w.learn.hand, p1, src)["candidates"];
  nlohmann::json jb = grasps_to_json(b, w.model, w.learn.hand, p2, src)["candidates"];
  EXPECT_EQ(ja.dump(), jb.dump());
}

// Progress within annealing (the segments run in tenths to report it) changes nothing but the
// lines reported: the same list, and the steps reported in order up to the last.
TEST(Planner, ProgressWithinAnnealingChangesNothingButTheLines) {
  World& w = world();
  PlanParams p = small_params();
  p.initial_grasps = 600;
  p.annealing.steps = 40;
  std::vector<std::string> lines;
  const PlanResult quiet = plan_grasps(w.model, w.learn.hand, w.test_view, p);
  const PlanResult told = plan_grasps(w.model, w.learn.hand, w.test_view, p, [&](const std::string& s) { lines.push_back(s); });
  const PlanSources src;
  EXPECT_EQ(grasps_to_json(quiet, w.model, w.learn.hand, p, src)["candidates"].dump(),
            grasps_to_json(told, w.model, w.learn.hand, p, src)["candidates"].dump());
  std::vector<int> steps;
  for (const std::string& l : lines)
    if (l.rfind("annealing: step ", 0) == 0) steps.push_back(std::stoi(l.substr(16)));
  ASSERT_GE(steps.size(), 5u);
  EXPECT_TRUE(std::is_sorted(steps.begin(), steps.end()));
  EXPECT_EQ(steps.back(), 40);
}

// Early rejection (bounds on the link terms not yet evaluated) only skips work:
// the ranked list is the one full evaluation of every proposal gives.
TEST(Planner, EarlyRejectionChangesNothingButTheWork) {
  World& w = world();
  PlanParams on = small_params(), off = small_params();
  on.initial_grasps = off.initial_grasps = 600;
  on.annealing.steps = off.annealing.steps = 60;
  off.annealing.early_rejection = false;
  const PlanResult a = plan_grasps(w.model, w.learn.hand, w.test_view, on);
  const PlanResult b = plan_grasps(w.model, w.learn.hand, w.test_view, off);
  EXPECT_GT(a.stats.early_rejections, a.stats.proposals / 10);
  EXPECT_EQ(b.stats.early_rejections, 0u);
  EXPECT_EQ(a.stats.proposals, b.stats.proposals);
  const PlanSources src;
  EXPECT_EQ(grasps_to_json(a, w.model, w.learn.hand, on, src)["candidates"].dump(),
            grasps_to_json(b, w.model, w.learn.hand, off, src)["candidates"].dump());
}

TEST(Planner, BadInputIsRefused) {
  World& w = world();
  PointCloud tiny;
  tiny.points = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  make_unorganised(tiny);
  EXPECT_THROW_MESSAGE(plan_grasps(w.model, w.learn.hand, tiny, small_params()), InputError, "no cluster of at least 100 points");
  GraspModel other = w.model;
  other.dof_names = {"x"};
  EXPECT_THROW_MESSAGE(plan_grasps(other, w.learn.hand, w.test_view, small_params()), InputError, "other actuated joints than the model's hand");
}

// The collision expert checks the motion the hand runs. Points just outside the grasp's fingers,
// low beside the object: the open reach (fingers kept at the pre-shape until the grasp pose, then
// shaped) passes its open fingers through them; the blended reach (fingers closing on the way
// down) never does. The squeeze is checked against the table only: it may press into the object.
TEST(Planner, OpenReachIsCheckedAsItRunsWithTheFingersOpenAtTheGraspPose) {
  World& w = world();
  PlanParams p = small_params();
  const PointCloud cube = cube_view({0.4, 0.3, 0.4});
  const SurfaceFeatures f = compute_features(cube, cube.viewpoint(), {});
  const SurfaceLookup lookup(f, p.distance);
  const auto qds = build_query_densities(w.model, build_object_view_model(f), lookup, p);
  const Pose X_WH = w.learn.demos[0].grasp().X_WH;
  SeenObject in;  // the points the collision expert sees
  // The open fingers span hand x in +-[0.040, 0.050], the grasp's +-[0.030, 0.040].
  for (double side : {-1.0, 1.0})
    for (double z = -0.065; z <= -0.045; z += 0.002)
      for (double y = -0.006; y <= 0.006; y += 0.002) in.object_points.push_back(X_WH * Eigen::Vector3d(side * 0.047, y, z));
  Eigen::VectorXd q(2);
  q << 0.01, 0.01;
  p.experts.open_reach = false;
  const RankedGrasp blended = evaluate_grasp(w.model, w.learn.hand, qds, in, p, 0, X_WH, q);
  p.experts.open_reach = true;
  const RankedGrasp open = evaluate_grasp(w.model, w.learn.hand, qds, in, p, 0, X_WH, q);
  EXPECT_LT(blended.max_penetration, 1e-6);
  EXPECT_NEAR(open.max_penetration, 0.003, 5e-4);
  EXPECT_LT(open.log_likelihood, blended.log_likelihood);
  // No shaping samples and the pre-shape at the grasp pose is still checked (the end of the reach).
  p.experts.shape_samples = 0;
  EXPECT_NEAR(evaluate_grasp(w.model, w.learn.hand, qds, in, p, 0, X_WH, q).max_penetration, 0.003, 5e-4);
}


TEST(Planner, CandidatesPerDemonstrationAddsTheBestOfTheOthersInRankOrder) {
  World& w = world();
  PlanParams p = small_params();
  p.candidates_out = 1;
  const PlanResult top = plan_grasps(w.model, w.learn.hand, w.test_view, p);
  p.candidates_per_demonstration = 1;
  const PlanResult more = plan_grasps(w.model, w.learn.hand, w.test_view, p);
  ASSERT_EQ(top.candidates.size(), 1u);
  ASSERT_GE(more.candidates.size(), 1u);
  // The best is the same grasp; after it, one of each other demonstration, in likelihood order.
  EXPECT_EQ(more.candidates[0].X_WH.matrix(), top.candidates[0].X_WH.matrix());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < more.candidates.size(); ++i) {
    const RankedGrasp& g = more.candidates[i];
    EXPECT_FALSE(g.demonstration.empty());
    EXPECT_TRUE(seen.insert(g.demonstration).second) << g.demonstration << " written twice";
    EXPECT_EQ(g.rank, static_cast<int>(i) + 1);
    if (i > 0) {
      EXPECT_GE(more.candidates[i - 1].log_likelihood, g.log_likelihood);
    }
  }
  // Both demonstrations of the world reach the list (each has unpruned chains on the cube).
  EXPECT_EQ(seen.size(), w.model.demonstrations.size());
}

// Few-contact grasp-view pairs (those Eq. 16 keeps only through zeta_fallback) are a reserve:
// ranked after every other candidate, at most reserve_candidates of them, flagged.
TEST(Planner, ReserveGraspViewsRankAfterAllOthersAndAreFlagged) {
  World& w = world();
  PlanParams p = small_params();
  p.candidates_out = 4;
  // The gripper's views all have two contact models: give the first demonstration's views one.
  GraspModel model = w.model;
  for (GraspView& gv : model.grasp_views)
    if (gv.grasp == 0) gv.links.pop_back(), gv.prototypes.pop_back();
  const PlanResult plain = plan_grasps(model, w.learn.hand, w.test_view, p);
  for (const RankedGrasp& g : plain.candidates) EXPECT_FALSE(g.reserve);
  p.reserve_max_contacts = 1;
  p.reserve_candidates = 2;
  const PlanResult r = plan_grasps(model, w.learn.hand, w.test_view, p);
  int reserves = 0;
  bool reserve_seen = false;
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const RankedGrasp& g = r.candidates[i];
    EXPECT_EQ(g.reserve, model.grasp_views[static_cast<std::size_t>(g.grasp_view)].grasp == 0) << "rank " << g.rank;
    EXPECT_EQ(g.rank, static_cast<int>(i) + 1);
    if (g.reserve) ++reserves, reserve_seen = true;
    else EXPECT_FALSE(reserve_seen) << "a reserve candidate ranked above rank " << g.rank;
  }
  EXPECT_GE(reserves, 1);
  EXPECT_LE(reserves, 2);
  EXPECT_LE(static_cast<int>(r.candidates.size()) - reserves, p.candidates_out);
  // Off (0), the same list as without the field.
  p.reserve_max_contacts = 0;
  const PlanResult off = plan_grasps(model, w.learn.hand, w.test_view, p);
  ASSERT_EQ(off.candidates.size(), plain.candidates.size());
  for (std::size_t i = 0; i < off.candidates.size(); ++i)
    EXPECT_EQ(off.candidates[i].X_WH.matrix(), plain.candidates[i].X_WH.matrix());
}
