// Teaching a grasp by demonstration in simulation: a teaching spec places the
// hand relative to an object and names its pre-shape and closing direction;
// teaching settles the object, closes the hand to contact (h^g), records the
// approach, captures the views and writes a demonstration folder.
//
// Spec (JSON), paths relative to the spec's folder:
//   {
//     "name": "box-side-wrap",
//     "scene": "../scenes/box_upright.json",
//     "hand": "../hands/five_finger/five_finger.urdf",
//     "wrist_in_object": {"p": [x, y, z], "q": [w, x, y, z]},  // X_OH, object frame
//     "preshape": {"JOINT": rad, ...},    // h^t, the approach shape (unnamed: 0)
//     "closed": {"JOINT": rad, ...},      // where closing heads (unnamed: their pre-shape)
//     "approach_axis": [-1, 0, 0],        // hand-frame direction the wrist backs off along
//     "approach_distance": 0.10,          // m
//     "views": 7, "view_distance": 0.7,   // cameras on a ring around the object
//     "squeeze": 0.3,                     // squeeze = grasp + squeeze (grasp - preshape)
//     "crop_radius": 0.3                  // m: view points farther from the object are dropped
//   }
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/learning/demonstration.h"
#include "hardware/sim/grasp_trial.h"

namespace gengrasp::hardware {

struct TeachOptions {
  bool run_trial = true;  // try the taught grasp in simulation and record the outcome
  bool record = true;     // capture the views and write the demonstration (false: only try it)
};

struct TeachResult {
  Demonstration demo;
  int touching_links = 0;
  bool trial_run = false;
  bool lift_success = false;
  double object_rise_m = 0.0;
  sim::TrialOutcome trial;  // the whole outcome when trial_run
};

// Teaches the spec into `out_dir` (created; demonstration.json and view*.pcd).
// Throws InputError naming the spec file and the key for bad input.
TeachResult teach(const std::string& spec_path, const std::string& out_dir, const TeachOptions& options = {});

// Replays the demonstration in `demo_dir`, taught from `spec_path`, in simulation: the spec's
// scene and squeeze, the demonstration's recorded approach and grasp (not re-closed). This is how
// a bundled demonstration is checked to still lift its object.
sim::TrialOutcome replay_demonstration(const std::string& spec_path, const std::string& demo_dir);

}  // namespace gengrasp::hardware
