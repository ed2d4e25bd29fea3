// A grasp tried in MuJoCo, after the protocol of simulation.md:
//   hand at the pre-grasp (first wrist pose, fingers at the pre-shape)
//   -> reach along the wrist path with the fingers at the pre-shape, then shape
//      them to the grasp at the grasp pose (open reach; or, blended, the fingers
//      go to the grasp shape while the wrist moves: motion.h)
//   -> close towards the squeeze configuration (position control, bounded force)
//   -> lift 20 cm in 2 s -> hold 1 s            => lift success
//   -> six pushes of 10 x m newtons (+x, -x, +y, -y, +z, -z; m the object's mass
//      in kg, about its weight, as DexGraspBench applies them), 1 s each  => robust success.
// The object starts at its settled pose. The hand's weight is compensated
// (the arm carries it); the wrist follows a mocap body through a weld.
// A trial is a pure function of (scene, grasp, seed): the seed only draws the
// optional perturbation of the object's pose (`pose_jitter`, off by default).
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "hardware/motion/grasp.h"
#include "hardware/motion/motion.h"
#include "hardware/sim/mujoco/hand_mjcf.h"
#include "hardware/sim/mujoco/mjcf.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::sim {

struct TrialParams {
  double pregrasp_time = 0.2;       // s at the pre-grasp before moving
  double reach_speed = 0.15;        // m/s along the wrist path (0.1 m per rad of turning counts too)
  double min_reach_time = 0.5;      // s
  motion::ReachStyle reach_style = motion::ReachStyle::kOpenReach;  // the fingers stay open on the reach (motion.h)
  double shape_time = 0.4;          // s shaping the fingers to the grasp at the grasp pose (open reach)
  double close_time = 0.6;          // s ramping the fingers from the grasp to the squeeze
  // Reach and close last long enough that no joint passes this fraction of its
  // velocity limit (min_segment_time in grasp.h; default_velocity_limit where
  // the URDF gives none), as the gate's timed trajectory does.
  double joint_speed_fraction = 0.9;
  double default_velocity_limit = 1.0;  // rad/s (m/s)
  double close_hold = 0.3;          // s after closing, before lifting
  double lift_height = 0.20;        // m
  double lift_time = 2.0;           // s
  double hold_time = 1.0;           // s
  bool pushes = true;               // run the six pushes (robust success)
  bool pushes_only_if_lifted = false;  // skip them when the lift failed (robust fails either way)
  double push_force_per_kg = 10.0;  // N per kg of the object's mass (10 x m N, simulation.md)
  double push_time = 1.0;           // s per direction
  double lift_success_height = 0.10;  // m the object's centre of mass must have risen after the hold
  double tipped_over_deg = 60.0;      // an object whose up axis turned further has tipped over
  double max_displacement = 0.05;   // m, relative to the palm, for robust success
  double max_rotation_deg = 15.0;   // deg, relative to the palm, for robust success
  double pose_jitter = 0.0;         // m (and rad / 10): seeded perturbation of the object's pose
  double trace_period = 0.1;        // s between recorded samples of the motion (0: none)
  bool record_snapshots = false;    // keep every link's pose at the named moments (TrialOutcome::snapshots)
  double frame_period = 0.0;        // s: with record_snapshots, also every link's pose this often (frames; 0: none)
  double max_phase_time = 120.0;    // s of simulated time per phase at most (InputError beyond)
  // A simulation that blows up (MuJoCo's "bad qacc": it then resets the whole state, so the rest
  // of the trial means nothing) is run again from the start at half the timestep, at most this
  // often; the contact stiffness (PhysicsOptions::contact_timeconst) stays as it is.
  int unstable_retries = 2;
  PhysicsOptions physics;
  HandMjcfOptions hand;
};

// One recorded moment of a trial (for audits and plots).
struct TrialSample {
  double time = 0.0;                  // s
  std::string phase;                  // pregrasp, reach, close, settle_grip, lift, hold, push+x, ...
  Pose X_WH = Pose::Identity();  // wrist reached
  Pose X_WO = Pose::Identity();       // object
  int hand_object_contacts = 0;       // contact points between hand and object
};

struct TrialOutcome {
  bool lift_success = false;
  bool robust_success = false;
  bool pushes_run = false;               // false: robustness was not tested (--no-pushes)
  double object_rise_m = 0.0;            // height its centre of mass gained after the hold
  double object_tilt_deg = 0.0;          // how far its up axis turned from the start to after the hold
  bool tipped_over = false;              // ... past TrialParams::tipped_over_deg
  double object_displacement_m = 0.0;    // relative to the palm, end of closing -> end of trial
  double object_rotation_deg = 0.0;      // likewise
  double push_displacement_m = 0.0;      // largest during the pushes, relative to the palm at their start
  double push_rotation_deg = 0.0;
  std::vector<std::string> links_in_contact;  // hand links touching the object after the hold
  double initial_penetration_m = 0.0;    // deepest hand-object or hand-table overlap at the pre-grasp
  bool hand_table_contact = false;       // the hand touched the table before the lift (to avoid)
  double reach_displacement_m = 0.0;     // the object's motion in the world from the start to the
  double reach_rotation_deg = 0.0;       //   end of the reach (the hand should not push it)
  int closed_contact_links = 0;          // hand links touching the object once the grip is built
  Pose X_WH_reached = Pose::Identity();  // wrist pose reached at the end of closing
  Eigen::VectorXd q_closed;              // joint values measured then (within the limits): where the fingers stopped
  double wrist_error_m = 0.0;            // its distance from the commanded grasp pose
  double simulated_time_s = 0.0;
  double timestep_s = 0.0;               // the timestep it ran at (halved after each blow-up: unstable_retries)
  bool unstable = false;                 // it blew up even at the smallest timestep tried: the outcome means nothing
  std::vector<std::string> warnings;     // notes on the model (balanced inertias) and MuJoCo warnings
  std::vector<TrialSample> trace;        // the motion, every trace_period
  // With params.record_snapshots: the hand's links and the object at pregrasp,
  // grasp, closed, lifted and (with pushes) pushed (core/common/trial_record.h).
  std::vector<TrialSnapshot> snapshots;
  std::vector<TrialSnapshot> frames;     // with params.frame_period too: the whole trial, "moment" the phase
};

// Runs one trial. `settled` is the object's pose on the table (settle.h).
// Throws InputError when the grasp has no wrist pose or the wrong joint count.
TrialOutcome run_trial(const Scene& scene, const ObjectModel& object, const SettledObject& settled,
                       const HandModel& hand, const motion::Grasp& grasp, std::uint64_t seed,
                       const TrialParams& params = {});

// The outcome as JSON: lift_success, robust_success, object_displacement_m,
// object_rotation_deg, links_in_contact, initial_penetration_m, and the rest;
// with `trace`, the recorded motion too.
nlohmann::json outcome_json(const TrialOutcome& outcome, bool trace = false);

// The trial as a TRIAL.json record: the outcome's snapshots, the object's visual
// mesh, the table and the hand (`hand_urdf` as it should be written).
TrialRecord make_trial_record(const TrialOutcome& outcome, const Scene& scene, const ObjectModel& object,
                              const HandModel& hand, const std::string& hand_urdf);

}  // namespace gengrasp::sim
