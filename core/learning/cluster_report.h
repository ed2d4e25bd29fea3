// What a model's clusters hold, for researchers debugging cluster quality
// (`gengrasp model info --clusters`): for each prototype (Eq. 23) its exemplar
// and members, the demonstration, view and link each came from, and each
// member's distance to the exemplar (Eq. 22), recovered from the weights of
// Eq. 24 that the model stores: w_k / w_exemplar = exp(-xi d_k), d dimensionless
// in [0, 1] (1 at ModelDistanceParams::cap(), as far as unrelated models).
#pragma once

#include <string>
#include <vector>

#include "core/learning/grasp_model.h"

namespace gengrasp {

struct ClusterReportParams {
  // A member this far from its exemplar or farther is flagged: half the distance cap, its
  // surface differs from the exemplar's over half the range the distance measures (in the
  // paper's ten-demonstration model most members lie within 0.3; the farthest, palms, 0.5-0.8).
  double outlier_distance = 0.5;
};

struct ClusterMember {
  int model = -1;            // index into GraspModel::contact_models
  std::string demonstration;  // the grasp's name ("" when the model names none)
  int grasp = -1, view = -1;
  std::string link;
  double weight = 0.0;       // P(k | C_l)
  double distance = 0.0;     // to the exemplar, dimensionless (Eq. 22 / cap)
  bool exemplar = false;
  bool outlier = false;
};

struct ClusterSummary {
  int prototype = -1;
  std::string link;          // the exemplar's
  std::vector<ClusterMember> members;  // the exemplar first, then by distance
  int links = 0;             // distinct links among the members
  int demonstrations = 0;    // distinct demonstrations among them
  double farthest = 0.0;
  int outliers = 0;
};

// xi is the model's (params.prototype.xi; 1 when absent). Throws InputError when a
// prototype's indices or weights do not fit the model.
std::vector<ClusterSummary> cluster_report(const GraspModel& model, const ClusterReportParams& params = {});

}  // namespace gengrasp
