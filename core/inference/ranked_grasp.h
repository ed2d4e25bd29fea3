// A grasp as planning ranks it (Sec. 6): the hand's pose and posture, the terms of its
// likelihood (Eqs. 34-36) and its reach-to-grasp trajectory. The planner's output, what
// GRASPS.json records (grasp_io.h) and what the hardware executes (hardware/motion).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/pose.h"

namespace gengrasp {

struct TrajectoryPoint {
  std::string label;           // "pregrasp", "grasp", "squeeze"
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd q;
};

struct LinkTerm {
  int link = -1;
  int prototype = -1;
  double log_query = 0.0;      // log Q_l(i)(kin_i(h))
};

struct RankedGrasp {
  int rank = 0;
  int grasp_view = -1;         // index into GraspModel::grasp_views
  int seed_link = -1;          // the link whose query density generated it
  std::string demonstration;   // the name of the demonstration its grasp-view pair came from
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd q;
  double log_likelihood = 0.0;      // log ||L|| (Eq. 36), what the list is ranked by
  double log_collision = 0.0;       // log L_W
  double log_hand_config = 0.0;     // log L_C = log C^g(h_c)
  double log_query = 0.0;           // log L_Q = sum of link terms
  double query_exponent = 1.0;      // N_max / N_gm
  double max_penetration = 0.0;     // m, along the path
  bool reserve = false;             // from a reserve grasp-view pair (PlanParams::reserve_max_contacts)
  std::vector<LinkTerm> links;
  std::vector<TrajectoryPoint> trajectory;
};

}  // namespace gengrasp
