// Why a trial's grasp did not hold, in the classes the study reports (issue 15), judged from
// the trial's outcome in the order the trial runs: the reach, the table, the closing, the lift.
#pragma once

#include <string>
#include <vector>

#include "hardware/sim/trial/grasp_trial.h"

namespace gengrasp::sim {

struct FailureThresholds {
  double reach_displacement_m = 0.02;  // the object moved this far before the fingers closed
  double reach_rotation_deg = 10.0;    // ... or turned this much
};

// "" for a robust success; otherwise one of
//   "simulation unstable"      MuJoCo blew up even at the smallest timestep tried (grasp_trial.h)
//   "moved during the reach"   the hand pushed or knocked the object before closing
//   "hand hit the table"       the hand touched the table before the lift
//   "closed on nothing"        no link touched the object once the grip was built
//   "slipped on the lift"      touched, then lost: no link touches it after the hold
//   "dropped in the pushes"    lifted, but the pushes moved it out of the palm (robust failure)
//   "other"                    still touching after the hold but not risen 10 cm
std::string failure_class(const TrialOutcome& outcome, const FailureThresholds& thresholds = {});

// The classes above, in that order (for tables).
const std::vector<std::string>& failure_classes();

}  // namespace gengrasp::sim
