// Test sets of the study (hardware/experiment/testset.h) and failure classes (failure_class.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "../../expect_error.h"
#include "core/common/error.h"
#include "hardware/experiment/failure_class.h"
#include "hardware/experiment/testset.h"
#include "../../common/shared_data.h"

namespace gengrasp::sim {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("gengrasp_testset_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

const char* kHead = R"({"format": "gengrasp-testset", "version": 1, "name": "t",
  "camera": {"look_from": [0.6, 0, 0.5], "look_at": [0, 0, 0.05]}, "seed": 40, "cases": )";

TEST(TestSet, BundledMiniSetLoadsWithOneCameraAndSeedsPerCase) {
  const TestSet t = load_testset(std::string(GENGRASP_SOURCE_DIR) + "/tests/data/study/mini.json");
  EXPECT_EQ(t.name, "mini");
  ASSERT_EQ(t.cases.size(), 3u);
  EXPECT_EQ(t.cases[0].name, "ball");
  EXPECT_FALSE(t.cases[0].thick);
  EXPECT_TRUE(t.cases[1].thick);
  for (size_t k = 0; k < t.cases.size(); ++k) {
    ASSERT_EQ(t.cases[k].scene.cameras.size(), 1u);
    EXPECT_EQ(t.cases[k].scene.seed, 300 + k);
    EXPECT_NEAR(t.cases[k].scene.cameras[0].look_from.x(), 0.65, 1e-12);
  }
  EXPECT_EQ(t.cases[1].scene.object.name, "can40");
}

TEST(TestSet, EveryBundledTestSetLoads) {
  const fs::path dir = fs::path(GENGRASP_SOURCE_DIR) / "assets" / "testsets";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no assets/testsets";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    if (e.path().stem() == "ycb" && !fs::is_directory(testdata::shared_data_dir())) continue;  // needs ../shared
    const TestSet t = load_testset(e.path().string());
    EXPECT_FALSE(t.cases.empty()) << e.path();
  }
}

TEST(TestSet, BadFilesAreNamedWithTheCase) {
  const auto fails_with = [](const std::string& cases, const std::string& needle) {
    const std::string p = write_temp("bad.json", std::string(kHead) + cases + "}");
    try {
      load_testset(p);
      ADD_FAILURE() << "accepted " << cases;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
    fs::remove(p);
  };
  const std::string ball = R"("object": {"procedural": "ball"})";
  fails_with("[]", "'cases' must be a non-empty list");
  fails_with(R"([{"name": "a", )" + ball + R"(}, {"name": "a", )" + ball + "}]", "used twice");
  fails_with(R"([{"name": "../x", )" + ball + "}]", "'name' must be");
  fails_with(R"([{"name": "a", "colour": 1, )" + ball + "}]", "'colour' is not a known key");
  fails_with(R"([{"name": "a", "object": {"procedural": "teapot"}}])", "case 'a'");
  fails_with(R"([{"name": "a", "thick": 1, )" + ball + "}]", "'thick' must be true or false");
  const std::string other = write_temp("other.json", R"({"format": "x", "version": 1, "camera": {}, "cases": []})");
  EXPECT_THROW_MESSAGE(load_testset(other), InputError, "'format' must be \"gengrasp-testset\"");
  fs::remove(other);
  EXPECT_THROW_MESSAGE(load_testset("/nonexistent/testset.json"), InputError, "cannot be read");
}

TEST(FailureClass, FollowsTheTrialInOrder) {
  TrialOutcome o;
  o.robust_success = true;
  o.lift_success = true;
  EXPECT_EQ(failure_class(o), "");
  o.robust_success = false;
  EXPECT_EQ(failure_class(o), "dropped in the pushes");
  o.lift_success = false;
  o.links_in_contact = {"index_distal"};
  o.closed_contact_links = 3;
  EXPECT_EQ(failure_class(o), "other");
  o.tipped_over = true;  // still touching, turned over instead of lifted
  EXPECT_EQ(failure_class(o), "tipped over");
  o.tipped_over = false;
  o.links_in_contact.clear();
  EXPECT_EQ(failure_class(o), "slipped on the lift");
  o.closed_contact_links = 0;
  EXPECT_EQ(failure_class(o), "closed on nothing");
  o.hand_table_contact = true;
  EXPECT_EQ(failure_class(o), "hand hit the table");
  o.reach_rotation_deg = 25.0;
  EXPECT_EQ(failure_class(o), "moved during the reach");
  o.reach_rotation_deg = 0.0;
  o.reach_displacement_m = 0.03;
  EXPECT_EQ(failure_class(o), "moved during the reach");
  for (const std::string& c : failure_classes()) EXPECT_FALSE(c.empty());
}

}  // namespace
}  // namespace gengrasp::sim
