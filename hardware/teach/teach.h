// Teaching a grasp by demonstration in simulation: a teaching spec places the
// hand relative to an object and names its pre-shape and closing direction;
// teaching settles the object, closes the hand to contact (h^g, in physics by
// default), records the approach, captures the views and writes a
// demonstration folder.
//
// Spec (JSON), paths relative to the spec's folder:
//   {
//     "name": "box-side-wrap",
//     "scene": "../scenes/box_upright.json",
//     "hand": "../hands/five_finger/five_finger.urdf",
//     "wrist_in_object": {"p": [x, y, z], "q": [w, x, y, z]},  // X_OH, object frame
//     "preshape": {"JOINT": rad, ...},    // h^t, the approach shape (unnamed: 0)
//     "closed": {"JOINT": rad, ...},      // where closing heads (unnamed: their pre-shape); within the joint limits
//     "approach_axis": [-1, 0, 0],        // hand-frame direction the wrist backs off along
//     "approach_distance": 0.10,          // m
//     "views": 7, "view_distance": 0.7,   // cameras on a ring around the object
//     "squeeze": 0.3,                     // squeeze = grasp + squeeze (grasp - preshape)
//     "crop_radius": 0.3,                 // m: view points farther from the object are dropped
//     "close": "physics"                  // how h^g is found (below)
//   }
//
// "close": "physics" (default) closes the fingers in MuJoCo (hardware/sim/trial/physics_close.h): the
// wrist moved in along the approach and held at the grasp pose, the object free on the table, each
// finger stopping when one of its links touches the object with a small force (the object's
// motion and the forces are reported). Any other value is an InputError naming the spec. "kinematic" closes the hand model against
// points sampled on the object's surface instead (hardware/teach/close_to_contact.h), no physics.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <map>
#include <string>
#include <vector>

#include "core/learning/demonstration.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_close.h"

namespace gengrasp::hardware {

struct TeachOptions {
  bool run_trial = true;  // try the taught grasp in simulation and record the outcome
  bool record = true;     // capture the views and write the demonstration (false: only try it)
  sim::PhysicsCloseParams physics_close;  // how "close": "physics" closes (p_HS is set from the spec's approach)
};

struct TeachResult {
  Demonstration demo;
  std::string close_method;                     // "physics" or "kinematic" (the spec's "close")
  int touching_links = 0;                       // links touching the object at the grasp h^g
  std::vector<std::string> touching_link_names;  // which, in the hand's link order
  bool closed_in_physics = false;
  sim::PhysicsCloseResult physics_close;        // what closing found (forces, object motion) when in physics
  bool trial_run = false;
  bool lift_success = false;
  double object_rise_m = 0.0;
  sim::TrialOutcome trial;  // the whole outcome when trial_run
};

// A teaching spec as read: paths made absolute (relative to the spec's folder), defaults filled.
struct TeachSpec {
  std::string path;  // the spec file
  std::string name, scene, hand;
  Pose X_OH = Pose::Identity();        // wrist_in_object
  std::map<std::string, double> preshape, closed;
  Eigen::Vector3d approach_axis{-1, 0, 0};  // unit, hand frame
  double approach_distance = 0.10;
  int views = 7;
  double view_distance = 0.7;
  double squeeze = 0.3;
  std::string close = "physics";
  double crop_radius = 0.3;
};

// Reads a spec; throws InputError naming the file and the key.
TeachSpec read_teach_spec(const std::string& spec_path);

// h^t (the pre-shape, unnamed dofs 0, clamped into the limits) and the target closing heads for
// (the pre-shape with the spec's "closed" values). Throws InputError naming the spec for an
// unknown joint or a closed value outside its limits.
void teach_postures(const TeachSpec& spec, const HandModel& hand, Eigen::VectorXd& q_open, Eigen::VectorXd& q_closed);

// Teaches the spec into `out_dir` (created; demonstration.json and view*.pcd).
// Throws InputError naming the spec file and the key for bad input.
TeachResult teach(const std::string& spec_path, const std::string& out_dir, const TeachOptions& options = {});

// Replays the demonstration in `demo_dir`, taught from `spec_path`, in simulation: the spec's
// scene and squeeze, the demonstration's recorded approach and grasp (not re-closed). This is how
// a bundled demonstration is checked to still lift its object.
sim::TrialOutcome replay_demonstration(const std::string& spec_path, const std::string& demo_dir);

// The ring of cameras teaching records its views from: `views` cameras looking at `centre` from
// `distance`, alternating between two heights (35 and 55 degrees of elevation).
std::vector<sim::CameraSpec> teaching_cameras(const Eigen::Vector3d& centre, int views, double distance);

}  // namespace gengrasp::hardware
