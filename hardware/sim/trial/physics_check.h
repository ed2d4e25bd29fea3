// Trying the best candidates on the object as the view shows it (view_proxy.h)
// before one is executed: Eq. 36 ranks a grasp by how well its contacts match
// the demonstrations, not by whether it holds, and within the top ten the two
// are nearly unrelated (issue 16: AUC 0.56). Each candidate, best first, runs
// the same trial protocol (grasp_trial.h) on the stand-in until two held there;
// of those, the one the pushes moved least is chosen; when none held, rank 1. Nothing but the view is used: the stand-in is built
// from the view's points and camera position, its mass guessed from its size.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "core/common/param_fields.h"
#include "core/hand/hand_model.h"
#include "core/inference/planner.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/view_proxy.h"

namespace gengrasp::sim {

struct PhysicsCheckParams {
  // Best candidates tried on the stand-in (0: off, rank 1 is chosen). 10 by default in plan,
  // demo and experiment; evaluate tries it only when asked (--physics-check).
  int candidates = 10;
  // When none of those holds: the best candidate of each demonstration not yet tried, in rank
  // order, at most this many more (the planner writes them with candidates_per_demonstration).
  int other_demonstrations = 0;
  // When none of those holds either: the plan's reserve candidates (PlanParams::reserve_max_contacts),
  // best first, at most this many. A reserve candidate is never tried before.
  int reserve = 3;
  // At most this many of one demonstration among the `candidates` tried (0: no limit): the
  // best of each grasp type are tried before a type's lower-ranked ones, in rank order.
  int per_demonstration = 0;
  bool require_robust = true;  // choose the first that holds through the pushes there (else: lifts)
  bool try_all = false;        // try all `candidates` even after one held (to record them)
  // Candidates are tried, best first, until this many held (or none is left); of those, the one
  // the pushes moved least on the stand-in (push_displacement_m) is chosen. 1: the first that held.
  int held_wanted = 2;
  // A margin for the stand-in's errors of shape and place: a candidate that held is tried again
  // this many times with the stand-in moved by `jitter` (m in x and y, rad / 10 about z, seeded),
  // and is chosen only if it held every time; when none does, the first that held unmoved.
  int jitter_trials = 0;
  double jitter = 0.005;
  // Sliding friction of the hand and the stand-in in its trials. Below the world's 0.6 it asks
  // for a margin: only a grasp that holds with less friction than it will have is chosen.
  double friction = 0.6;
  bool record = false;         // keep the trials' snapshots (TrialOutcome::snapshots, for TRIAL.json)
  ViewProxyParams proxy;
};

// The parameters by dotted name (candidates, require_robust, proxy.cell, proxy.density, ...):
// what --check-set NAME=VALUE edits and what outputs record.
std::vector<ParamField> physics_check_fields(PhysicsCheckParams& p);

struct PhysicsCheck {
  int chosen = 0;                      // index into the plan's candidates
  bool held = false;                   // the chosen one held on the stand-in
  std::vector<TrialOutcome> outcomes;  // of the candidates tried, in the order tried
  std::vector<int> tried;              // their indices into the plan's candidates
  int jitter_runs = 0;                 // extra trials with the stand-in moved (jitter_trials)
  int front_pieces = 0, back_pieces = 0;
  double proxy_mass = 0.0;             // kg, guessed
  double seconds = 0.0;                // wall time of the check
  ViewProxy proxy;                     // the stand-in they ran on (frame T; outcomes are in T too)
};

// The candidate to execute among `plan.candidates` (in W, the view's frame, with
// `plan.object` and `plan.table`). With no table found or no candidates, or
// candidates = 0, rank 1 (index 0) unchanged. `trial` is the protocol to try
// them with (its pushes are forced on when require_robust).
PhysicsCheck physics_check(const PlanResult& plan, const HandModel& hand, const Eigen::Vector3d& p_WCamera,
                           const TrialParams& trial, const PhysicsCheckParams& params, std::uint64_t seed);

// The chosen candidate moved to rank 1, the others after it in their order, ranks renumbered.
void put_chosen_first(PlanResult& plan, int chosen);

// What GRASPS.json records of a check: the parameters, what each tried candidate did on the
// stand-in ("held", "lifted, not robust", "failed"), the chosen rank, the stand-in's guessed
// mass and pieces, the time, and a one-line summary.
nlohmann::json physics_check_json(const PhysicsCheck& check, PhysicsCheckParams params);

// The physics check on a plan, then the chosen candidate first (put_chosen_first); the record
// of physics_check_json. `trial` is the protocol the grasp will be judged by.
nlohmann::json check_and_rank(PlanResult& plan, const HandModel& hand, const Eigen::Vector3d& p_WCamera,
                              const TrialParams& trial, const PhysicsCheckParams& params, std::uint64_t seed);

}  // namespace gengrasp::sim
