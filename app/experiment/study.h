// The paper's study in simulation (Kopicki 2019, Sec. 7; issue 15): train every variant on
// each training regime, plan on every test case seen once, execute the best grasp in MuJoCo
// through the trial protocol (simulation.md) and record every trial.
//
// A trial is (regime, variant, test set, case). Regimes: "5" (the paper's first five
// demonstrations), "10" (all ten) and "AT" (autonomous training, Exp. 3: the ten plus the
// robust (by default; --at-from lift: lifting) rank-1 grasps of the 10-grasp run on the other objects, leave-one-object-out).
// Trials are numbered in the order regime, variant, test set, case; shard I of N runs the
// trials whose number is I mod N. Every trial is a pure function of the seed, the test case,
// the demonstrations and the parameters, so shards and thread counts change nothing.
//
// Output folder:
//   DIR/models/REGIME_VARIANT.ggm (+ .json: what training did)  the trained models
//   DIR/views/TESTSET/CASE.pcd                     the one view of each case
//   DIR/trials/REGIME/VARIANT/TESTSET/CASE/result.json   outcome, failure class, rank-1 grasp,
//                                                   timings (format gengrasp-study-trial)
//       .../TRIAL.json, failure.png                 the trial at its moments and its picture
//   DIR/self/VARIANT/TESTSET__CASE/                 robust 10-grasp trials as demonstrations
//   DIR/report.json, DIR/report.md, DIR/plots/*.png (study_report.h)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/inference/plan_params.h"
#include "core/learning/learner.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_check.h"

namespace gengrasp::app {

// Which trial records keep a drawable TRIAL.json (with the object's mesh: large for scans).
enum class TrialRecords { kNone, kFailures, kAll };

struct StudyOptions {
  std::vector<std::string> testsets;                        // test set files (testset.h)
  std::vector<std::string> variants{"A1", "A2", "A3", "A4", "A5", "A6"};
  std::vector<std::string> regimes{"5", "10"};              // of "5", "10", "AT"
  std::vector<std::string> at_variants{"A1", "A4"};         // the variants AT is run for
  std::string demos_dir;                                    // the ten demonstrations' folders
  // The paper's training grasps, in its order (Sec. 7, Fig. 12): the first five, then five more.
  std::vector<std::string> first_five{"pinch-support", "power-box", "handle", "pinch", "power-tube"};
  std::vector<std::string> next_five{"pinch-bottom", "rim-side", "rim", "power-edge", "power-handle"};
  std::string out;                                          // DIR
  std::uint64_t seed = 1;
  int threads = 0;                                          // planner and learner threads (0: all)
  int shard = 0, shards = 1;                                // --shard I/N (I from 0)
  TrialRecords records = TrialRecords::kFailures;
  bool pictures = true;                                     // failure.png for every failed trial
  bool progress = false;                                    // a line per trial on stderr
  // AT's self-taught demonstrations record the fingers where they stopped in the simulation
  // (the measured closed posture, as teaching does) rather than the planned grasp posture.
  bool self_closed_posture = true;
  // AT learns from the 10-grasp trials that held through the pushes (robust), not from every
  // one that lifted: chosen on the validation and tuning splits (README, The study).
  bool self_requires_robust = true;
  // The physics check (hardware/sim/trial/physics_check.h): the best K candidates tried on a stand-in
  // built from the view, and the first that holds there executed (candidates = 0: rank 1).
  sim::PhysicsCheckParams check;
  PlanParams plan;                                          // the paper's parameters by default
  LearnParams learn;
  sim::TrialParams trial;
};

// Runs this shard's trials (skipping those whose result.json is already there with the same
// key, so a killed run resumes) and, when it ran all of them (one shard), writes the report.
// Returns the number of trials run or reused. Throws InputError for a missing demonstration,
// a bad test set, an unknown variant or regime, or AT without the 10-grasp results.
int run_study(const StudyOptions& options);

}  // namespace gengrasp::app
