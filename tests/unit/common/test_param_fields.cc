// Every parameter a user can set (--set, --check-set, config files, a model's record) has a
// range; the defaults lie inside it and a value outside is refused naming the key.
#include <gtest/gtest.h>

#include <functional>
#include <utility>
#include <nlohmann/json.hpp>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/param_fields.h"
#include "core/inference/grasp_io.h"
#include "core/learning/learner.h"

using namespace gengrasp;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamFields, ARangeIsCheckedWithTheKeyAndTheRangeInTheMessage) {
  double x = 1.0;
  int n = 3;
  const std::vector<ParamField> fields = {field("a.x", x, "a length [m]", 0.0, 2.0), field("n", n, "a count", 1, 10)};
  apply_field_assignment(fields, "a.x=2");
  EXPECT_EQ(x, 2.0);
  const std::string m = message_of([&] { apply_field_assignment(fields, "a.x=2.5"); });
  EXPECT_NE(m.find("\"a.x\" must lie in [0, 2], got 2.5"), std::string::npos) << m;
  EXPECT_EQ(x, 2.0);  // unchanged
  // An integer past int's range is refused, not wrapped into it.
  EXPECT_NE(message_of([&] { apply_field_assignment(fields, "n=4294967299"); }).find("\"n\" must lie in [1, 10]"),
            std::string::npos);
  EXPECT_EQ(n, 3);
  const std::string c = message_of([&] { apply_field_assignment(fields, "n=0", "--check-set"); });
  EXPECT_NE(c.find("--check-set"), std::string::npos) << c;
  EXPECT_NE(message_of([&] { apply_fields_json(fields, nlohmann::json{{"a", {{"x", -1.0}}}}, "cfg.json"); })
                .find("cfg.json"),
            std::string::npos);
}

TEST(ParamFields, EveryDefaultLiesInItsRangeAndTheBoundsThatBoundMemoryHold) {
  // The defaults go back in through the checks unchanged (plan, learn; the physics check's in
  // tests/unit/sim/test_physics_check_params.cc).
  PlanParams plan;
  EXPECT_NO_THROW(apply_plan_json(plan_params_json(plan), plan, "defaults"));
  LearnParams learn;
  EXPECT_NO_THROW(apply_json(to_json(learn), learn, "defaults"));
  // Values that would exhaust memory or time, or mean nothing (found by trying them), are refused.
  // Each refusal names the key it refuses.
  const std::vector<std::pair<nlohmann::json, std::string>> bad = {
      {{{"query", {{"kernels", 2000000000}}}}, "\"query.kernels\" must lie in"},
      {{{"initial_grasps", -5}}, "\"initial_grasps\" must lie in"},
      {{{"initial_grasps", 99999999999LL}}, "\"initial_grasps\" must lie in"},
      {{{"annealing", {{"keep_fraction", 0.0}}}}, "\"annealing.keep_fraction\" must lie in"},
      {{{"experts", {{"squeeze_gamma", 1e300}}}}, "\"experts.squeeze_gamma\" must lie in"},
      {{{"candidates_out", 0}}, "\"candidates_out\" must lie in"},
      {{{"annealing", {{"selection_steps", {1, 2000000}}}}}, "\"annealing.selection_steps\" must hold step numbers"}};
  for (const auto& refusal : bad) {
    const nlohmann::json& j = refusal.first;
    const std::string& says = refusal.second;
    PlanParams p;
    EXPECT_THROW_MESSAGE(apply_plan_json(j, p, "x"), InputError, says) << j.dump();
  }
  LearnParams l;
  EXPECT_THROW_MESSAGE(apply_json({{"clustering", {{"damping", 1.0}}}}, l, "x"), InputError, "clustering.damping");
}
