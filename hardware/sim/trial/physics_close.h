// Closing a taught hand onto an object in physics (MuJoCo): how teaching in
// simulation finds the grasp configuration h^g from the pre-shape h^t.
//
// The wrist moves in to X_WH (optionally from an approach start, p_HS) and is
// held there (mocap weld); the object lies free on the table from its settled
// pose, gravity is on and the hand's weight is compensated (the arm carries
// it), as in the trial (grasp_trial.h). Every actuated dof that
// differs between `q_open` and `q_closed` has its position target moved from
// open towards closed, all in proportion (the straight line in joint space
// that kinematic closing, hardware/teach/close_to_contact.h, also follows), the
// fastest at `joint_speed`. A dof stops as soon as any link its joint(s) move
// (the subtrees below them, mimic joints included) is pressed by the object
// with a normal force above `touch_force`: its target is then held where the
// joint measures plus `hold_offset` towards closed; should its links lose the
// object (it shifted), that target is set again, and the finger finds it.
// A proximal link's touch stops the proximal joint while the distal joints
// keep closing, and the finger wraps. Closing ends when every moving dof has
// stopped or reached its target (or after `time_limit`); the hand then holds
// still for `settle_time` and h^g is measured.
// A pure function of its inputs (MuJoCo is deterministic).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"
#include "hardware/sim/mujoco/hand_mjcf.h"
#include "hardware/sim/mujoco/mjcf.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::sim {

struct PhysicsCloseParams {
  // The hand moves in first, fingers at q_open, from the wrist's start S (p_HS in the grasp's hand
  // frame H, same orientation) to X_WH, like the trial's reach; zero: it starts at X_WH.
  Eigen::Vector3d p_HS = Eigen::Vector3d::Zero();  // m
  double approach_speed = 0.15;  // m/s (the trial's reach speed), smoothstep
  double min_approach_time = 0.5;  // s
  double approach_hold = 0.1;    // s at X_WH before the fingers start closing
  // The closing's defaults keep a light object still: on the bundled 0.12 kg peg, pushed by two
  // fingers from one side with nothing opposite (the pinch), 0.5 rad/s and 0.005 rad tipped it by
  // 3 degrees; these move it less than 1 degree (hardware/sim/README.md).
  double joint_speed = 0.3;     // rad/s (m/s) of the dof whose target moves farthest; the others in proportion
  double touch_force = 0.2;     // N: a link pressed harder than this by the object stops the dofs that move it
  double hold_offset = 0.002;   // rad (m): a stopped dof's target, past its measured value towards closed
  bool regain_contact = true;   // a stopped dof whose links no longer press on the object sets that target again
  double min_motion = 1e-6;     // rad (m): dofs that move less between open and closed are left at open
  double time_limit = 10.0;     // s of closing at most (at the default speed: ranges up to 3 rad)
  double settle_time = 0.3;     // s holding the targets after closing, before h^g is measured
  PhysicsOptions physics;
  HandMjcfOptions hand;
};

// How a dof's closing ended.
enum class DofStop {
  kLeft,       // it does not move between open and closed
  kContact,    // a link it moves touched the object
  kTarget,     // it reached its closed value without touching
  kTimeLimit,  // still closing when time_limit passed
};
// "left", "contact", "target", "time_limit".
const char* dof_stop_name(DofStop stop);

struct DofClosing {
  std::string name;           // the actuated joint
  DofStop stop = DofStop::kLeft;
  double progress = 0.0;      // fraction of the way from open to closed its target had moved when it stopped
};

struct LinkTouch {
  std::string link;
  double normal_force_n = 0.0;  // the object's normal force on the link at the end, summed over contact points
};

struct PhysicsCloseResult {
  Eigen::VectorXd q;                // h^g: measured after settling, clamped into the limits (size num_dof)
  std::vector<LinkTouch> touching;  // links touching the object at the end, in the hand's link order
  std::vector<DofClosing> dofs;     // per dof, in q order
  double peak_force_n = 0.0;        // largest normal force on one link at any step of closing
  double approach_displacement_m = 0.0;  // the object's motion from its settled pose while the hand moved in
  double approach_rotation_deg = 0.0;
  double object_displacement_m = 0.0;  // its motion while the fingers closed (end of the approach -> end of settling)
  double object_rotation_deg = 0.0;
  double initial_penetration_m = 0.0;  // deepest hand-object or hand-table overlap at the start (q_open)
  double grasp_penetration_m = 0.0;    // likewise when the hand arrived at X_WH, before closing
  bool hand_table_contact = false;     // the hand touched the table while moving in or closing
  double closing_time_s = 0.0;         // simulated time the fingers closed until no dof was still closing
  double simulated_time_s = 0.0;       // with the settling
  std::vector<std::string> warnings;   // notes on the model and MuJoCo warnings
};

// Closes the hand (wrist at X_WH, world frame) from q_open towards q_closed
// (both size hand.num_dof(), clamped into the limits) on the object at
// `settled.X_WO`. Throws InputError (naming the scene) for wrong sizes.
PhysicsCloseResult close_in_physics(const Scene& scene, const ObjectModel& object, const SettledObject& settled,
                                    const HandModel& hand, const Pose& X_WH, const Eigen::VectorXd& q_open,
                                    const Eigen::VectorXd& q_closed, const PhysicsCloseParams& params = {});

// The result as JSON: touching [{link, normal_force_n}], dofs [{name, stop,
// progress}], peak_force_n, approach_displacement_m, approach_rotation_deg,
// object_displacement_m, object_rotation_deg, initial_penetration_m,
// grasp_penetration_m, hand_table_contact, closing_time_s, simulated_time_s,
// warnings.
nlohmann::json physics_close_json(const PhysicsCloseResult& result);

}  // namespace gengrasp::sim
