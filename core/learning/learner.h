// Learning from demonstration (Sec. 5 and Alg. 1, Kopicki 2019): from demonstrated
// grasps to a GraspModel.
#pragma once

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/learning/affinity_propagation.h"
#include "core/learning/contact_model.h"
#include "core/learning/contact_selection.h"
#include "core/learning/demonstration.h"
#include "core/learning/grasp_model.h"
#include "core/learning/learn_report.h"
#include "core/learning/hand_config_model.h"
#include "core/learning/model_distance.h"
#include "core/learning/prototype.h"
#include "core/learning/variant.h"

namespace gengrasp {

class HandModel;

struct LearnParams {
  Variant variant;                 // A4 by default (see variant.h)
  ViewPrepParams prep;             // how each demonstration view is prepared
  FeatureParams features;          // normals/curvatures (1.5 cm), FPFH (2 cm)
  ContactModelParams contact;      // Eqs. 10-14
  SelectionParams selection;       // Eqs. 15-17: eta 0.2, zeta 3
  ModelDistanceParams distance;    // Eqs. 18-22: w_lin 1, w_ang 0.01
  AffinityPropagationParams clustering;  // Frey & Dueck; median preference
  PrototypeParams prototype;       // Eqs. 23-24: xi 1
  HandConfigParams hand_config;    // Eqs. 25-26: alpha 100, beta 1, 1000 kernels
  std::uint64_t seed = 1;
  int threads = 0;                 // 0: all hardware threads
  LearnParams();                   // demonstration views: table removal on, 3 mm voxels
};

// The parameters as JSON (recorded in the model file) and back; unknown keys
// in `j` are an InputError naming `source`.
nlohmann::json to_json(const LearnParams& p);
void apply_json(const nlohmann::json& j, LearnParams& p, const std::string& source);

// The features of one prepared demonstration view (world frame, facing the camera).
struct LearnedView {
  SurfaceFeatures features;
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();
};

// Progress messages ("grasp 2/5: 7 views, 31 contact models") for the command line.
using LearnProgress = std::function<void(const std::string&)>;

// Learns a grasp model from demonstrations that all use `hand`. Throws
// InputError when a demonstration names another hand, a joint the hand does
// not have, or a view that cannot be prepared.
// `report`, when given, receives what training did (learn_report.h).
GraspModel learn_grasp_model(const HandModel& hand, const std::vector<Demonstration>& demos,
                             const LearnParams& params, const LearnProgress& progress = {},
                             LearnReport* report = nullptr);

// The same from views already turned into features (tests, autonomous
// training): views[g] are grasp g's views, in the world frame.
GraspModel learn_grasp_model_from_views(const HandModel& hand,
                                        const std::vector<Demonstration>& demos,
                                        const std::vector<std::vector<LearnedView>>& views,
                                        const LearnParams& params, const LearnProgress& progress = {},
                                        LearnReport* report = nullptr);

}  // namespace gengrasp
