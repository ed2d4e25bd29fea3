// What training did, for people debugging cluster quality and for tests (`gengrasp train --report`):
// every candidate contact model with its norm (Eq. 14) and whether selection kept it (Eqs. 15-17),
// the symmetric distances of the kept models (Eq. 22), the clusters with exemplar and members,
// affinity propagation's settings and convergence, and the time per stage.
//
// JSON (indices into the kept models, in "kept" order):
//   {"models": [{"link": NAME, "view": m, "grasp": g, "demonstration": NAME, "norm": x, "kept": bool}],
//    "kept": [index into models, ...],
//    "distance_matrix": [[...], ...],
//    "clusters": [{"exemplar": i, "members": [i, ...], "link": NAME}],
//    "affinity_propagation": {"preference": p, "damping": l, "iterations": n, "converged": bool},
//    "views_kept": {"DEMONSTRATION": [m, ...]},
//    "stage_s": {"views": s, "contact_models": s, "hand_configs": s, "selection": s, "distances": s,
//                "clustering": s, "prototypes": s, "total": s}}   (GraspModel::timing)
#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/learning/affinity_propagation.h"

namespace gengrasp {

struct GraspModel;
struct LearnTiming;

struct LearnReport {
  struct Model {
    int link = -1, view = -1, grasp = -1;
    double norm = 0.0;
    bool kept = false;
  };
  std::vector<Model> models;              // every candidate, in learning order
  Eigen::MatrixXd distance_matrix;        // Eq. 22 over the kept models (empty without merging)
  AffinityPropagationResult ap;           // exemplars / assignment index the kept models
  double damping = 0.0;
};

nlohmann::json learn_report_json(const LearnReport& report, const GraspModel& model);

// Seconds per learning stage as JSON (also `gengrasp train --json`'s "stage_time_s").
nlohmann::json learn_timing_json(const LearnTiming& timing);

}  // namespace gengrasp
