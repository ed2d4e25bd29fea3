#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "../../expect_error.h"
#include "../gate_test_util.h"
#include "hardware/driver/sim_driver.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/gate.h"

using namespace gengrasp;
using namespace gengrasp::hardware;
using nlohmann::json;

namespace {

// A folder with the book scene and, for the view written at `view` first, a GRASPS.json of the
// book grasp that bob approved.
struct BookApproval {
  test::TempDir dir;
  std::string view = dir / "view.pcd", grasps = dir / "grasps.json", approval = dir / "approval.json";
  std::string scene = dir / "book.json", log = dir / "audit.jsonl";
  void approve(const std::string& controller = "") const {
    const HandModel& hand = test::five_finger();
    test::write_book_scene(scene);
    test::write_grasps(grasps, test::five_finger_urdf(), view, {test::book_grasp(hand)}, hand);
    ApprovalRequest req;
    req.grasps_path = grasps;
    req.view_path = view;
    req.out_path = approval;
    req.operator_name = "bob";
    req.controller = controller;
    approve_grasp(req, AuditLog(log));
  }
};

}  // namespace

TEST(SimDriver, ApproveThenExecuteInSimulationLifts) {
  BookApproval b;
  test::write_view(b.view, "book");
  b.approve();
  const std::string &view = b.view, &approval = b.approval, &scene = b.scene, &log = b.log;

  SimDriverParams p;
  p.pushes = false;  // lift success only: keeps the test short
  SimDriver driver(scene, p);
  const auto t0 = std::chrono::steady_clock::now();
  const json out = driver.execute(Gate(AuditLog(log)).check(approval, view, driver.name()));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("execute_wall_s", std::to_string(wall));
  EXPECT_TRUE(out["lift_success"].get<bool>()) << out.dump(1);
  EXPECT_FALSE(out["hand_table_contact"].get<bool>());
  EXPECT_EQ(out["status"], "lifted");
  EXPECT_EQ(out["seed"], 1);

  const auto lines = test::read_jsonl(log);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["event"], "approval");
  EXPECT_EQ(lines[1]["event"], "execution_started");
  EXPECT_EQ(lines[1]["driver"], "sim");
  EXPECT_EQ(lines[2]["event"], "execution");
  EXPECT_EQ(lines[2]["operator"], "bob");
  EXPECT_EQ(lines[2]["result"]["lift_success"], true);
  EXPECT_EQ(lines[2]["record_hash"], lines[0]["record_hash"]);
}

TEST(SimDriver, BadSceneIsAnInputErrorBeforeAnythingMoves) {
  test::TempDir dir;
  test::write_text(dir / "sunk.json", R"({"object": {"procedural": "box"}, "pose": {"p": [0, 0, -0.05]}})");
  EXPECT_THROW_MESSAGE(SimDriver(dir / "sunk.json"), InputError, "inside the table");
  EXPECT_THROW_MESSAGE(SimDriver(dir / "missing.json"), InputError, "scene file not found");
}

TEST(SimDriver, AViewOfAnotherSceneIsRefusedBeforeAnythingMoves) {
  // Issue 19: a bottle's approval ran in the mug's scene. The approved view must show the scene.
  BookApproval b;
  // Points 30 cm from the book, in the air: another scene's object.
  test::write_text(b.view, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0.3 0.3 0.1\n0.31 0.3 0.1\n");
  b.approve();
  const std::string &view = b.view, &approval = b.approval, &scene = b.scene, &log = b.log;
  SimDriver driver(scene);
  try {
    driver.execute(Gate(AuditLog(log)).check(approval, view, driver.name()));
    FAIL() << "executed in a scene the view does not show";
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "scene_mismatch");
    EXPECT_NE(std::string(e.what()).find("0 of its 2 points"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::count_events(log, "execution_started"), 0);
  EXPECT_EQ(test::count_events(log, "refusal", "scene_mismatch"), 1);
}

TEST(SimDriver, AnApprovalBoundToAControllerIsRefusedInSimulation) {
  // Issue 19: approved for a real controller (approve --controller), not for the simulation.
  BookApproval b;
  test::write_view(b.view, "book");
  b.approve("lab-hand");
  SimDriver driver(b.scene);
  try {
    driver.execute(Gate(AuditLog(b.log)).check(b.approval, b.view, driver.name()));
    FAIL() << "a controller's approval ran in simulation";
  } catch (const GateRefusal& e) {
    EXPECT_EQ(e.reason(), "controller_mismatch");
    EXPECT_NE(std::string(e.what()).find("approved for controller 'lab-hand' only"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::count_events(b.log, "execution_started"), 0);
  EXPECT_EQ(test::count_events(b.log, "refusal", "controller_mismatch"), 1);
}
