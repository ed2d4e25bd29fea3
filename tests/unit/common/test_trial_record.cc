// TRIAL.json (core/common/trial_record.h): written and read back, and every
// malformed file refused with a message naming the file and the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/trial_record.h"

using namespace gengrasp;

namespace {

TrialRecord small_record() {
  TrialRecord r;
  r.hand_name = "gripper";
  r.hand_urdf = "hands/gripper.urdf";
  r.object_name = "tetra";
  r.object_vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  r.object_faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const char* m : {"pregrasp", "closed"}) {
    TrialSnapshot s;
    s.moment = m;
    s.time = r.snapshots.size() * 1.5;
    s.X_WO = make_pose(0, 0, 0.01 * r.snapshots.size(), 1, 0, 0, 0);
    s.links = {{"palm", make_pose(0, 0, 0.2, 1, 0, 0, 0)}, {"finger_a", make_pose(0.02, 0, 0.15, 1, 0, 0, 0)}};
    r.snapshots.push_back(s);
  }
  return r;
}

std::string message_of(const std::string& text) {
  try {
    parse_trial_record(text, "T.json", "/base");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TrialRecord, RoundTripsThroughJson) {
  nlohmann::json j = trial_record_to_json(small_record());
  j["outcome"] = {{"lift_success", true}, {"robust_success", false}, {"object_rise_m", 0.19}};
  const TrialRecord r = parse_trial_record(j.dump(), "T.json", "/base");
  EXPECT_EQ(r.hand_urdf, "/base/hands/gripper.urdf");
  EXPECT_EQ(r.object_faces.size(), 4u);
  EXPECT_TRUE(r.lift_success);
  EXPECT_FALSE(r.robust_success);
  EXPECT_DOUBLE_EQ(r.object_rise_m, 0.19);
  ASSERT_EQ(r.snapshots.size(), 2u);
  EXPECT_EQ(r.snapshots[1].moment, "closed");
  EXPECT_DOUBLE_EQ(r.snapshots[1].time, 1.5);
  ASSERT_EQ(r.snapshots[1].links.size(), 2u);  // by name (a JSON object: sorted)
  EXPECT_EQ(r.snapshots[1].links[0].first, "finger_a");
  EXPECT_TRUE(r.snapshots[1].links[0].second.isApprox(make_pose(0.02, 0, 0.15, 1, 0, 0, 0)));
  EXPECT_EQ(find_snapshot(r, "closed"), &r.snapshots[1]);
}

TEST(TrialRecord, FramesAndForcesRoundTripAndAreChecked) {
  TrialRecord rec = small_record();
  for (int i = 0; i < 3; ++i) {
    TrialSnapshot s = rec.snapshots[0];
    s.moment = i < 2 ? "reach" : "hold";
    s.time = 0.05 * i;
    s.forces = {{Eigen::Vector3d(0.01, 0.02, 0.03), Eigen::Vector3d(0.5, -0.25, 2.0)}};
    rec.frames.push_back(s);
  }
  const nlohmann::json good = trial_record_to_json(rec);
  const TrialRecord r = parse_trial_record(good.dump(), "T.json", "/base");
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.frames[2].moment, "hold");
  ASSERT_EQ(r.frames[1].forces.size(), 1u);
  EXPECT_TRUE(r.frames[1].forces[0].f_W.isApprox(Eigen::Vector3d(0.5, -0.25, 2.0)));
  EXPECT_TRUE(r.frames[1].forces[0].p_W.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  nlohmann::json j = good;
  j["frames"][2]["t"] = 0.0;
  EXPECT_NE(message_of(j.dump()).find("frames[2].t: frames must be in time order"), std::string::npos) << message_of(j.dump());
  j = good;
  j["frames"][1]["forces"][0] = {1, 2, 3};
  EXPECT_NE(message_of(j.dump()).find("frames[1].forces[0]"), std::string::npos) << message_of(j.dump());
  // A record without frames (older, or moments only) still reads.
  j = good;
  j.erase("frames");
  EXPECT_TRUE(parse_trial_record(j.dump(), "T.json", "/base").frames.empty());
}

TEST(TrialRecord, MalformedFilesNameTheFieldAndTheFile) {
  const nlohmann::json good = trial_record_to_json(small_record());
  EXPECT_NE(message_of("{").find("T.json: not valid JSON"), std::string::npos);
  nlohmann::json j = good;
  j["format"] = "gengrasp-grasps";
  EXPECT_NE(message_of(j.dump()).find("is not a trial record"), std::string::npos);
  j = good;
  j["version"] = 7;
  EXPECT_NE(message_of(j.dump()).find("version 7"), std::string::npos);
  j = good;
  j["object"]["faces"][1][2] = 9;
  EXPECT_NE(message_of(j.dump()).find("object.faces[1]"), std::string::npos) << message_of(j.dump());
  j = good;
  j["snapshots"] = nlohmann::json::array();
  EXPECT_NE(message_of(j.dump()).find("snapshots"), std::string::npos);
  j = good;
  j["snapshots"][0]["links"]["palm"]["q"] = {2, 0, 0, 0};
  EXPECT_NE(message_of(j.dump()).find("snapshots[0].links.palm.q"), std::string::npos) << message_of(j.dump());
  j = good;
  j["hand"].erase("urdf");
  EXPECT_NE(message_of(j.dump()).find("urdf"), std::string::npos);
  EXPECT_THROW_MESSAGE(load_trial_record("/nonexistent/T.json"), InputError, "/nonexistent/T.json: cannot open file");
}
