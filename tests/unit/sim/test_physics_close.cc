// Closing a taught hand in physics (hardware/sim/trial/physics_close.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "../expect_error.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pose_json.h"
#include "core/hand/hand_model.h"
#include "core/learning/learner.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_close.h"
#include "hardware/sim/trial/settle.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

// The inputs of closing as a bundled teaching spec (assets/demos/NAME.json) gives them.
struct Taught {
  Scene scene;
  ObjectModel object;
  SettledObject settled;
  HandModel hand;
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd open, closed;
  double squeeze = 0.3;
};

std::map<std::string, double> joints(const nlohmann::json& j) {
  std::map<std::string, double> out;
  for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value().get<double>();
  return out;
}

const Taught& taught(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Taught>> cache;
  std::unique_ptr<Taught>& t = cache[name];
  if (t) return *t;
  const std::string dir = test::source_dir() + "/assets/demos";
  const nlohmann::json spec = nlohmann::json::parse(read_file(dir + "/" + name + ".json"));
  t = std::make_unique<Taught>();
  t->scene = load_scene(dir + "/" + spec["scene"].get<std::string>());
  t->object = build_object(t->scene.object);
  t->settled = settle_object(t->scene, t->object);
  t->hand = load_hand(dir + "/" + spec["hand"].get<std::string>());
  t->X_WH = t->settled.X_WO * pose_from_json(spec["wrist_in_object"], name);
  t->open = clamp_to_limits(t->hand, joint_vector(t->hand, joints(spec["preshape"]), name));
  t->closed = t->open;
  for (const auto& [joint, v] : joints(spec["closed"])) t->closed[t->hand.dof_index(joint)] = v;
  t->squeeze = spec["squeeze"].get<double>();
  return *t;
}

// Closing as teaching closes: the hand moved in 10 cm along its -x first.
PhysicsCloseResult close(const Taught& t, const Pose& X_WH, PhysicsCloseParams p = {}) {
  p.p_HS = Eigen::Vector3d(-0.10, 0, 0);
  return close_in_physics(t.scene, t.object, t.settled, t.hand, X_WH, t.open, t.closed, p);
}

// The taught grasp tried as teaching tries it: approached 10 cm along the hand's -x.
TrialOutcome try_grasp(const Taught& t, const Eigen::VectorXd& q_grasp, bool pushes = false) {
  motion::Grasp g;
  g.where = "test";
  g.wrist_path = {t.X_WH * make_pose(Eigen::Vector3d(-0.10, 0, 0), Eigen::Quaterniond::Identity()), t.X_WH};
  g.pregrasp = t.open;
  g.grasp = q_grasp;
  g.squeeze = motion::extrapolate_squeeze(t.hand, t.open, q_grasp, t.squeeze);
  TrialParams p;
  p.pushes = pushes;
  return run_trial(t.scene, t.object, t.settled, t.hand, g, t.scene.seed, p);
}

}  // namespace

// On the bundled box and cylinder every closing finger stops on contact, each touching link
// pressed lightly, the object barely moves, and the grasp found lifts it.
TEST(PhysicsClose, FingersStopOnContactWithASmallForceAndTheGraspLifts) {
  for (const char* name : {"power-box", "power-tube"}) {
    const Taught& t = taught(name);
    const PhysicsCloseResult r = close(t, t.X_WH);
    ASSERT_EQ(r.q.size(), t.hand.num_dof());
    ASSERT_EQ(r.dofs.size(), static_cast<size_t>(t.hand.num_dof()));
    EXPECT_TRUE(within_limits(t.hand, r.q)) << name;
    for (int d = 0; d < t.hand.num_dof(); ++d) {
      const DofClosing& c = r.dofs[static_cast<size_t>(d)];
      EXPECT_EQ(c.name, t.hand.dof_names()[static_cast<size_t>(d)]);
      if (std::abs(t.closed[d] - t.open[d]) > 1e-6) {
        // Every closing dof stopped on the object, short of where it was heading.
        EXPECT_EQ(c.stop, DofStop::kContact) << name << " " << c.name;
        EXPECT_LT(c.progress, 1.0) << name << " " << c.name;
      } else {
        EXPECT_EQ(c.stop, DofStop::kLeft) << name << " " << c.name;
        EXPECT_NEAR(r.q[d], t.open[d], 0.01) << name << " " << c.name;
      }
    }
    // Each finger touches, lightly.
    for (const char* finger : {"thumb", "index", "middle", "ring", "little"}) {
      const auto on_finger = [&](const LinkTouch& l) { return l.link.rfind(finger, 0) == 0; };
      EXPECT_TRUE(std::any_of(r.touching.begin(), r.touching.end(), on_finger)) << name << " " << finger;
    }
    for (const LinkTouch& l : r.touching) {
      EXPECT_GT(l.normal_force_n, 0.0) << name << " " << l.link;
      EXPECT_LT(l.normal_force_n, 1.5) << name << " " << l.link;
    }
    EXPECT_LT(r.peak_force_n, 15.0) << name;
    EXPECT_LT(r.object_displacement_m, 0.001) << name;
    EXPECT_LT(r.object_rotation_deg, 1.0) << name;
    EXPECT_FALSE(r.hand_table_contact) << name;
    EXPECT_LT(r.initial_penetration_m, 1e-3) << name;
    EXPECT_TRUE(r.warnings.empty()) << name;

    const TrialOutcome out = try_grasp(t, r.q);
    EXPECT_TRUE(out.lift_success) << name << " rose " << out.object_rise_m;
    EXPECT_FALSE(out.hand_table_contact) << name;
  }
}

// Far from the object nothing stops a finger: every moving dof runs to its closed value.
TEST(PhysicsClose, InEmptySpaceEveryDofReachesItsTarget) {
  const Taught& t = taught("power-box");
  const Pose X_WH = make_pose(Eigen::Vector3d(0.3, 0.25, 0.35), Eigen::Quaterniond::Identity()) * t.X_WH;
  const PhysicsCloseResult r = close(t, X_WH);
  EXPECT_TRUE(r.touching.empty());
  EXPECT_EQ(r.peak_force_n, 0.0);
  EXPECT_FALSE(r.hand_table_contact);
  for (int d = 0; d < t.hand.num_dof(); ++d) {
    const DofClosing& c = r.dofs[static_cast<size_t>(d)];
    const bool moves = std::abs(t.closed[d] - t.open[d]) > 1e-6;
    EXPECT_EQ(c.stop, moves ? DofStop::kTarget : DofStop::kLeft) << c.name;
    EXPECT_NEAR(r.q[d], t.closed[d], 0.01) << c.name;
    if (moves) {
      EXPECT_EQ(c.progress, 1.0) << c.name;
    }
  }
  // The fastest dof's target moves at joint_speed: closing takes its range / speed.
  double farthest = 0;
  for (int d = 0; d < t.hand.num_dof(); ++d) farthest = std::max(farthest, std::abs(t.closed[d] - t.open[d]));
  EXPECT_NEAR(r.closing_time_s, farthest / PhysicsCloseParams().joint_speed, 0.01);
  EXPECT_LT(r.object_displacement_m, 1e-3);
}

// A pure function of its inputs.
TEST(PhysicsClose, SameInputsGiveTheSameResult) {
  const Taught& t = taught("pinch");
  const PhysicsCloseResult a = close(t, t.X_WH), b = close(t, t.X_WH);
  EXPECT_EQ(a.q, b.q);
  ASSERT_EQ(a.touching.size(), b.touching.size());
  for (size_t i = 0; i < a.touching.size(); ++i) {
    EXPECT_EQ(a.touching[i].link, b.touching[i].link);
    EXPECT_EQ(a.touching[i].normal_force_n, b.touching[i].normal_force_n);
  }
  EXPECT_EQ(a.object_displacement_m, b.object_displacement_m);
  EXPECT_EQ(a.simulated_time_s, b.simulated_time_s);
  EXPECT_EQ(physics_close_json(a).dump(), physics_close_json(b).dump());
}

TEST(PhysicsClose, WrongJointCountIsAnInputError) {
  const Taught& t = taught("pinch");
  EXPECT_THROW_MESSAGE(close_in_physics(t.scene, t.object, t.settled, t.hand, t.X_WH, Eigen::VectorXd::Zero(3), t.closed),
                       InputError, "joint values do not match hand");
}
