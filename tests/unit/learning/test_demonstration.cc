#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../expect_error.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/learning/demonstration.h"

using namespace gengrasp;
namespace fs = std::filesystem;

namespace {
struct DemoFixture : ::testing::Test {
  fs::path root;
  Demonstration demo;
  void SetUp() override {
    root = fs::temp_directory_path() / ("gg_demo_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "hands");
    fs::create_directories(root / "demos" / "d1");
    write_file_atomic((root / "hands" / "h.urdf").string(), "<robot name='h'/>");
    write_file_atomic((root / "demos" / "d1" / "view0.pcd").string(), "x");
    demo.name = "d1";
    demo.folder = (root / "demos" / "d1").string();
    demo.hand_urdf = (root / "hands" / "h.urdf").string();
    demo.hand_hash = file_hash(demo.hand_urdf);
    demo.object_name = "mug";
    demo.X_WO = make_pose(0.1, 0, 0.05, 1, 0, 0, 0);
    Waypoint a, g;
    a.X_WH = make_pose(0, 0, 0.3, 1, 0, 0, 0);
    a.joints = {{"j1", 0.1}};
    g.X_WH = make_pose(0, 0, 0.2, 0, 1, 0, 0);
    g.joints = {{"j1", 0.8}};
    demo.trajectory = {a, g};
    demo.views = {{(root / "demos" / "d1" / "view0.pcd").string(), make_pose(1, 0, 1, 1, 0, 0, 0)}};
  }
  void TearDown() override { fs::remove_all(root); }
  std::string json_path() const { return (fs::path(demo.folder) / "demonstration.json").string(); }
  void edit(const std::string& from, const std::string& to) {
    std::string s = read_file(json_path());
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    write_file_atomic(json_path(), s);
  }
  std::string load_error() {
    try {
      load_demonstration(demo.folder);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};
}  // namespace

TEST_F(DemoFixture, SaveLoadRoundTrip) {
  save_demonstration(demo);
  const Demonstration d = load_demonstration(demo.folder);
  EXPECT_EQ(d.name, "d1");
  EXPECT_EQ(d.hand_urdf, demo.hand_urdf);
  ASSERT_EQ(d.trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(d.grasp().joints.at("j1"), 0.8);
  EXPECT_DOUBLE_EQ(d.approach().joints.at("j1"), 0.1);
  EXPECT_TRUE(d.grasp().X_WH.isApprox(demo.trajectory[1].X_WH, 1e-12));
  ASSERT_EQ(d.views.size(), 1u);
  EXPECT_EQ(d.views[0].cloud_path, demo.views[0].cloud_path);
  ASSERT_TRUE(d.views[0].X_WC.has_value());
  // Paths are stored relative to the folder so demonstrations can move.
  EXPECT_NE(read_file(json_path()).find("\"../../hands/h.urdf\""), std::string::npos);
  const auto all = load_demonstrations((root / "demos").string());
  EXPECT_EQ(all.size(), 1u);
}

TEST_F(DemoFixture, HandChangedSinceTeachingIsRefused) {
  save_demonstration(demo);
  write_file_atomic(demo.hand_urdf, "<robot name='other'/>");
  EXPECT_NE(load_error().find("hash mismatch"), std::string::npos);
}

TEST_F(DemoFixture, BadFieldsNameTheFileAndField) {
  save_demonstration(demo);
  edit("\"approach_index\": 0", "\"approach_index\": 5");
  std::string e = load_error();
  EXPECT_NE(e.find("demonstration.json"), std::string::npos);
  EXPECT_NE(e.find("approach_index"), std::string::npos);

  save_demonstration(demo);
  edit("\"view0.pcd\"", "\"missing.pcd\"");
  EXPECT_NE(load_error().find("views[0].cloud"), std::string::npos);

  save_demonstration(demo);
  edit("\"version\": 1", "\"version\": 7");
  EXPECT_NE(load_error().find("unsupported version"), std::string::npos);

  save_demonstration(demo);
  edit("\"trajectory\"", "\"trajectoryX\"");
  EXPECT_NE(load_error().find("missing \"trajectory\""), std::string::npos);

  // A camera 1e300 m away (issue 19): refused, naming the view's camera.
  save_demonstration(demo);
  {
    nlohmann::json j = nlohmann::json::parse(read_file(json_path()));
    j["views"][0]["camera"]["p"][1] = 1e300;
    write_file_atomic(json_path(), j.dump());
  }
  e = load_error();
  EXPECT_NE(e.find("views[0].camera.p"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;

  write_file_atomic(json_path(), "{not json");
  EXPECT_NE(load_error().find("not valid JSON"), std::string::npos);
  EXPECT_THROW_MESSAGE(load_demonstrations((root / "hands").string()), InputError, "holds no demonstration");
}
