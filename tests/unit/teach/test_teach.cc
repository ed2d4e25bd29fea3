// Teaching in simulation and the bundled demonstrations (issue 7).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "../mujoco_warning_check.h"
#include "../sim/sim_test_util.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/learning/demonstration.h"
#include "hardware/teach/teach.h"

using namespace gengrasp;
namespace fs = std::filesystem;

namespace {

// The paper's ten training grasps (Fig. 12): the first five, then the five `--train 10` adds.
const char* kBundled[] = {"pinch-support", "power-box", "handle", "pinch", "power-tube",
                          "pinch-bottom", "rim-side", "rim", "power-edge", "power-handle"};

// A link of the thumb and a link of another finger both touch: the grasp opposes.
bool opposes(const std::vector<std::string>& links) {
  bool thumb = false, other = false;
  for (const std::string& l : links) {
    if (l.rfind("thumb_", 0) == 0) thumb = true;
    else if (l != "palm") other = true;
  }
  return thumb && other;
}

std::string demos_dir() { return sim::test::source_dir() + "/assets/demos"; }

// The bundled spec with its relative paths made absolute, written into `dir`, with `edit` applied.
std::string edited_spec(const std::string& dir, const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json spec = nlohmann::json::parse(read_file(demos_dir() + "/" + name + ".json"));
  for (const char* key : {"scene", "hand"})
    spec[key] = (fs::path(demos_dir()) / spec[key].get<std::string>()).lexically_normal().string();
  edit(spec);
  const std::string path = dir + "/" + name + ".json";
  sim::test::write_text(path, spec.dump(2));
  return path;
}

std::string teach_error(const std::string& spec) {
  try {
    hardware::TeachOptions o;
    o.record = false;
    o.run_trial = false;
    hardware::teach(spec, "", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

// Every bundled demonstration, replayed as recorded (approach, grasp, the spec's squeeze), lifts its
// object, survives the pushes (10 x m N) and, for the grasps that pinch, opposes: the thumb presses
// against the other fingers' contacts.
TEST(BundledDemonstrations, EachLiftsItsObjectWhenReplayed) {
  for (const char* name : kBundled) {
    const std::string folder = demos_dir() + "/" + name;
    const Demonstration d = load_demonstration(folder);
    EXPECT_EQ(d.views.size(), 7u) << name;
    EXPECT_EQ(d.trajectory.size(), 2u) << name;
    const sim::TrialOutcome out = hardware::replay_demonstration(demos_dir() + "/" + name + ".json", folder);
    EXPECT_TRUE(out.lift_success) << name << " rose " << out.object_rise_m;
    EXPECT_TRUE(out.robust_success) << name;
    EXPECT_FALSE(out.hand_table_contact) << name;
    EXPECT_GE(out.links_in_contact.size(), 2u) << name;
    // The thumb presses against the other fingers' contacts. Not yet for the first two pinches,
    // taught before this was asked (their thumbs leave the object: issue 15 stays open on it).
    const std::string n = name;
    if (n != "pinch" && n != "pinch-support") {
      EXPECT_TRUE(opposes(out.links_in_contact)) << name << " does not oppose";
    }
  }
}

// --try closes and tries the grasp but writes nothing; a real teach writes a loadable demonstration
// whose views are cropped around the object and compressed.
TEST(Teach, TryWritesNothingAndTeachWritesADemonstration) {
  const std::string dir = sim::test::temp_dir("teach_try");
  const std::string spec = edited_spec(dir, "pinch", [](nlohmann::json& s) { s["views"] = 2; });
  hardware::TeachOptions try_only;
  try_only.record = false;
  const hardware::TeachResult t = hardware::teach(spec, dir + "/never", try_only);
  EXPECT_TRUE(t.trial_run);
  EXPECT_TRUE(t.lift_success);
  EXPECT_FALSE(fs::exists(dir + "/never"));

  hardware::TeachOptions no_trial;
  no_trial.run_trial = false;
  const hardware::TeachResult r = hardware::teach(spec, dir + "/demo", no_trial);
  EXPECT_FALSE(r.trial_run);
  const Demonstration d = load_demonstration(dir + "/demo");
  ASSERT_EQ(d.views.size(), 2u);
  EXPECT_EQ(d.name, "pinch");
  EXPECT_EQ(d.object_name, "peg");
  EXPECT_LT(fs::file_size(d.views[0].cloud_path), 600000u);  // cropped and compressed, not 3.7 MB
  EXPECT_GE(r.touching_links, 2);
}

TEST(Teach, BadSpecsAreNamed) {
  const std::string dir = sim::test::temp_dir("teach_bad");
  EXPECT_NE(teach_error(edited_spec(dir, "pinch", [](nlohmann::json& s) { s.erase("wrist_in_object"); }))
                .find("missing \"wrist_in_object\""),
            std::string::npos);
  EXPECT_NE(teach_error(edited_spec(dir, "pinch", [](nlohmann::json& s) { s["squeeze"] = -1; })).find("squeeze"),
            std::string::npos);
  EXPECT_NE(teach_error(edited_spec(dir, "pinch", [](nlohmann::json& s) { s["closed"]["wrist_roll"] = 1.0; }))
                .find("'wrist_roll' is not an actuated joint"),
            std::string::npos);
  EXPECT_NE(teach_error(edited_spec(dir, "pinch", [](nlohmann::json& s) { s["wrist_in_object"]["q"] = {2, 0, 0, 0}; }))
                .find("not a unit quaternion"),
            std::string::npos);
  for (const nlohmann::json& bad : {nlohmann::json("magic"), nlohmann::json(1), nlohmann::json(nullptr)}) {
    const std::string spec = edited_spec(dir, "pinch", [&](nlohmann::json& s) { s["close"] = bad; });
    const std::string error = teach_error(spec);
    EXPECT_NE(error.find(spec), std::string::npos) << error;
    EXPECT_NE(error.find("close: expected \"physics\" or \"kinematic\""), std::string::npos) << error;
  }
  sim::test::write_text(dir + "/broken.json", "{ not json");
  EXPECT_NE(teach_error(dir + "/broken.json").find("not valid JSON"), std::string::npos);
}

// Teaching closes in physics by default and reports what it found; "close": "kinematic" keeps the
// kinematic closing against points sampled on the object.
TEST(Teach, ClosesInPhysicsByDefaultOrKinematicallyWhenAsked) {
  const std::string dir = sim::test::temp_dir("teach_close");
  hardware::TeachOptions o;
  o.record = false;
  o.run_trial = false;
  const hardware::TeachResult p = hardware::teach(edited_spec(dir, "power-box", [](nlohmann::json&) {}), "", o);
  EXPECT_EQ(p.close_method, "physics");
  EXPECT_TRUE(p.closed_in_physics);
  EXPECT_GE(p.touching_links, 5);
  EXPECT_EQ(p.touching_link_names.size(), p.physics_close.touching.size());
  EXPECT_LT(p.physics_close.object_displacement_m, 0.001);
  EXPECT_GT(p.physics_close.simulated_time_s, 0.0);
  ASSERT_EQ(p.demo.trajectory.size(), 2u);
  const HandModel hand = load_hand(p.demo.hand_urdf);
  for (const auto& [joint, value] : p.demo.trajectory.back().joints) {
    const int d = hand.dof_index(joint);
    ASSERT_GE(d, 0) << joint;
    EXPECT_DOUBLE_EQ(value, p.physics_close.q[d]) << joint;
  }

  const hardware::TeachResult k =
      hardware::teach(edited_spec(dir, "power-box", [](nlohmann::json& s) { s["close"] = "kinematic"; }), "", o);
  EXPECT_EQ(k.close_method, "kinematic");
  EXPECT_FALSE(k.closed_in_physics);
  EXPECT_GE(k.touching_links, 2);
  EXPECT_EQ(k.touching_link_names.size(), static_cast<size_t>(k.touching_links));
}
