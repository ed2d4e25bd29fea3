// GRASPS.json read back by core (read_grasps, read_grasp_motion): what the writer wrote, and
// one set of refusals for every reader (the pictures, the simulator, the gate).
#include <gtest/gtest.h>

#include "../expect_error.h"
#include "../learning/learning_fixture.h"
#include "core/common/error.h"
#include "core/inference/grasp_io.h"
#include "core/inference/planner.h"

using namespace gengrasp;
using namespace gengrasp::testing;

namespace {

struct Written {
  LearningWorld learn = make_learning_world(2);
  GraspModel model;
  PlanResult plan;
  nlohmann::json grasps;
  Written() {
    LearnParams lp = gripper_params("A4");
    model = learn_grasp_model_from_views(learn.hand, learn.demos, learn.views, lp);
    PlanParams p;
    p.query.kernels = 1000;
    p.initial_grasps = 600;
    p.annealing.steps = 40;
    p.threads = 2;
    p.seed = 3;
    plan = plan_grasps(model, learn.hand, cube_on_table_view({0.4, 0.3, 0.4}), p);
    grasps = grasps_to_json(plan, model, learn.hand, p, PlanSources{});
  }
};

Written& written() {
  static Written w;
  return w;
}

std::string refusal(const nlohmann::json& j, const HandModel& hand) {
  try {
    read_grasps(j, hand, "GRASPS.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GraspRead, ReadsBackWhatTheWriterWrote) {
  Written& w = written();
  ASSERT_FALSE(w.plan.candidates.empty());
  const std::vector<GraspRecord> read = read_grasps(w.grasps, w.learn.hand, "GRASPS.json");
  ASSERT_EQ(read.size(), w.plan.candidates.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const RankedGrasp& g = w.plan.candidates[i];
    const GraspRecord& r = read[i];
    EXPECT_EQ(r.rank, g.rank);
    EXPECT_NEAR(r.log_likelihood, g.log_likelihood, 1e-9 * std::max(1.0, std::abs(g.log_likelihood)));
    EXPECT_TRUE(r.X_WH.isApprox(g.X_WH, 1e-9));
    EXPECT_TRUE(r.q.isApprox(g.q, 1e-12));
    ASSERT_EQ(r.trajectory.size(), g.trajectory.size());
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
      EXPECT_EQ(r.trajectory[k].label, g.trajectory[k].label);
      EXPECT_TRUE(r.trajectory[k].X_WH.isApprox(g.trajectory[k].X_WH, 1e-9));
      EXPECT_TRUE(r.trajectory[k].q.isApprox(g.trajectory[k].q, 1e-12));
    }
    ASSERT_TRUE(r.experts.has_value());
    EXPECT_NEAR(r.experts->collision, g.log_collision, 1e-9);
    EXPECT_NEAR(r.experts->hand_config, g.log_hand_config, 1e-9);
    EXPECT_NEAR(r.experts->query, g.log_query, 1e-9);
    EXPECT_EQ(r.demonstration, g.demonstration);
    EXPECT_EQ(r.links.size(), g.links.size());
    EXPECT_EQ(r.reserve, g.reserve);
  }
}

TEST(GraspRead, TheReserveFlagIsWrittenOnlyWhenSetAndReadBack) {
  Written& w = written();
  for (const auto& c : w.grasps["candidates"]) EXPECT_FALSE(c.contains("reserve"));
  PlanResult flagged = w.plan;
  flagged.candidates.back().reserve = true;
  const nlohmann::json j = grasps_to_json(flagged, w.model, w.learn.hand, PlanParams{}, PlanSources{});
  const std::vector<GraspRecord> read = read_grasps(j, w.learn.hand, "GRASPS.json");
  EXPECT_TRUE(read.back().reserve);
  EXPECT_FALSE(read.front().reserve);
  nlohmann::json bad = j;
  bad["candidates"][0]["reserve"] = "yes";
  EXPECT_NE(refusal(bad, w.learn.hand).find("\"reserve\" is not true or false"), std::string::npos);
}

TEST(GraspRead, SortsByRank) {
  Written& w = written();
  ASSERT_GE(w.grasps["candidates"].size(), 2u);
  nlohmann::json j = w.grasps;
  std::swap(j["candidates"][0], j["candidates"][1]);
  const std::vector<GraspRecord> read = read_grasps(j, w.learn.hand, "GRASPS.json");
  EXPECT_EQ(read[0].rank, 1);
  EXPECT_EQ(read[1].rank, 2);
}

TEST(GraspRead, OneSetOfRefusalsNamingTheField) {
  Written& w = written();
  const HandModel& hand = w.learn.hand;
  const std::string joint = hand.dof_names()[0];
  auto edited = [&](auto edit) {
    nlohmann::json j = w.grasps;
    edit(j["candidates"][0]);
    return refusal(j, hand);
  };
  EXPECT_NE(edited([&](nlohmann::json& c) { c["joints"].erase(joint); }).find("gives no value for joint '" + joint + "'"),
            std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["joints"]["no_such_joint"] = 0.1; }).find("does not actuate"),
            std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["joints"][joint] = 2147483648.0; }).find("far outside its limits"),
            std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["wrist"]["p"][0] = 1e6; }).find("m out"), std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["trajectory"][1]["joints"].erase(joint); }).find("trajectory[1].joints"),
            std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["rank"] = 0; }).find("rank"), std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["links"][0]["link"] = "no_link"; }).find("names no link"),
            std::string::npos);
  EXPECT_NE(edited([&](nlohmann::json& c) { c["experts"]["query"] = "x"; }).find("\"query\" is not a finite number"),
            std::string::npos);
  EXPECT_EQ(edited([](nlohmann::json& c) { c.erase("experts"); }), "");  // optional
}

TEST(GraspRead, TheMotionAloneIsWhatAnApprovalBinds) {
  Written& w = written();
  const nlohmann::json& c = w.grasps["candidates"][0];
  nlohmann::json content = {{"wrist", c["wrist"]}, {"joints", c["joints"]}, {"trajectory", c["trajectory"]}};
  const GraspMotionRecord m = read_grasp_motion(content, w.learn.hand, "GRASPS.json (rank 1)");
  EXPECT_TRUE(m.q.isApprox(w.plan.candidates[0].q, 1e-12));
  EXPECT_EQ(m.trajectory.size(), w.plan.candidates[0].trajectory.size());
  content.erase("joints");
  EXPECT_THROW_MESSAGE(read_grasp_motion(content, w.learn.hand, "GRASPS.json (rank 1)"), InputError, "has no \"joints\"");
}
