#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include <mujoco/mujoco.h>
#include <unistd.h>

#include "../expect_error.h"
#include "core/common/error.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/settle.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

Scene procedural_scene(const std::string& object_json, const std::string& pose_json) {
  return parse_scene(R"({"object": )" + object_json + R"(, "pose": )" + pose_json + "}", "test.json", "/tmp");
}

}  // namespace

TEST(Settle, BoxDroppedTiltedComesToRestOnTheTable) {
  // Tilted 20 degrees about x and held 4 cm up: it falls and lies flat.
  const Scene s = procedural_scene(R"({"procedural": "box"})",
                                   R"({"p": [0, 0, 0.1], "q": [0.9848078, 0.1736482, 0, 0]})");
  const ObjectModel m = build_object(s.object);
  const SettledObject r = settle_object(s, m);
  EXPECT_TRUE(r.at_rest);
  EXPECT_NEAR(r.lowest_z, 0.0, 0.002);
  // Lying on a face: its z axis is along a world axis.
  const Eigen::Matrix3d R = r.X_WO.rotation();
  double best = 0;
  for (int i = 0; i < 3; ++i) best = std::max(best, std::abs(R(2, i)));
  EXPECT_GT(best, 0.999);
}

TEST(Settle, UprightMugStaysUprightWhereItWasPut) {
  const Scene s = procedural_scene(R"({"procedural": "mug"})", R"({"p": [0.05, -0.02, 0.0]})");
  const ObjectModel m = build_object(s.object);
  const SettledObject r = settle_object(s, m);
  EXPECT_TRUE(r.at_rest);
  EXPECT_NEAR(r.lowest_z, 0.0, 0.002);
  EXPECT_NEAR((r.X_WO.translation() - Eigen::Vector3d(0.05, -0.02, 0)).head<2>().norm(), 0.0, 0.003);
  EXPECT_GT(r.X_WO.rotation()(2, 2), 0.999);
}

TEST(Settle, SameSceneSettlesIdentically) {
  const Scene s = procedural_scene(R"({"procedural": "bottle"})",
                                   R"({"p": [0, 0, 0.08], "q": [0.9961947, 0.0871557, 0, 0]})");
  const ObjectModel m = build_object(s.object);
  const SettledObject a = settle_object(s, m), b = settle_object(s, m);
  EXPECT_EQ(a.X_WO.matrix(), b.X_WO.matrix());
  EXPECT_EQ(a.time, b.time);
}

TEST(Settle, ObjectInsideTheTableIsRefused) {
  const Scene s = procedural_scene(R"({"procedural": "box"})", R"({"p": [0, 0, -0.03]})");
  const ObjectModel m = build_object(s.object);
  try {
    settle_object(s, m);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inside the table"), std::string::npos) << e.what();
  }
  const Scene off = procedural_scene(R"({"procedural": "box"})", R"({"p": [2.0, 0, 0.0]})");
  EXPECT_THROW_MESSAGE(settle_object(off, m), InputError, "centre of mass is not above the table top");
}

TEST(Settle, YcbMugWithVhacdPieces) {
  if (!test::have_ycb_mug()) GTEST_SKIP() << "no ../shared YCB mug";
  const std::string dir = test::ycb_mug_dir();
  const Scene s = parse_scene(R"({"object": {"mesh": "textured.obj", "collision": "textured_vhacd.stl", "mass": 0.118},
                                  "pose": {"p": [0, 0, 0.05]}})",
                              "ycb.json", dir);
  const auto t0 = std::chrono::steady_clock::now();
  const ObjectModel m = build_object(s.object);
  const SettledObject r = settle_object(s, m);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("build_and_settle_s", std::to_string(secs));
  EXPECT_GT(m.pieces.size(), 4u);
  EXPECT_TRUE(r.at_rest);
  EXPECT_NEAR(r.lowest_z, 0.0, 0.003);
}

TEST(Settle, AnObjectFarAboveTheTableIsRefusedNotSimulatedForEver) {
  // Issue 19: at z = 9e15 MuJoCo went unstable, reset its clock to 0, and settling never ended.
  const auto t0 = std::chrono::steady_clock::now();
  for (const char* z : {"9e15", "2.5"}) {
    const Scene s = procedural_scene(R"({"procedural": "box"})", std::string(R"({"p": [0, 0, )") + z + "]}");
    const ObjectModel m = build_object(s.object);
    try {
      settle_object(s, m);
      ADD_FAILURE() << "settled an object dropped from z = " << z;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("above the table"), std::string::npos) << e.what();
    }
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(MuJoCo, WarningsGoToStderrNotALogFileInTheWorkingDirectory) {
  // Issue 19: MuJoCo's default handler appended to MUJOCO_LOG.TXT wherever the program ran.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gengrasp_mjlog_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  {
    const Scene s = procedural_scene(R"({"procedural": "box"})", R"({"p": [0, 0, 0.0]})");
    settle_object(s, build_object(s.object));  // installs the handlers
    testing::internal::CaptureStderr();
    mju_warning("a test warning");
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("MuJoCo warning: a test warning"), std::string::npos) << err;
  }
  fs::current_path(before);
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
  fs::remove_all(dir);
}
