// A learned grasp model: contact models, their prototypes, hand-configuration
// models and the grasp-view pairs that tie them together (Sec. 5, Kopicki 2019).
// Immutable after learning or loading; inference reads it from many threads.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/density/kernel_density.h"
#include "core/learning/contact_model.h"
#include "core/learning/hand_config_model.h"
#include "core/learning/variant.h"

namespace gengrasp {

// A cluster prototype M^C_l (Eqs. 23-24): the mixture of the cluster's members
// weighted by P(k | C_l). Without merging each contact model is its own prototype.
struct ContactPrototype {
  int exemplar = -1;                 // index into GraspModel::contact_models
  std::vector<int> members;          // indices into GraspModel::contact_models
  std::vector<double> member_weights;  // P(k | C_l), summing to 1, aligned with members
  KernelDensity density{2};          // over u (link pose in the surface frame) and r
  SurfacePatch patch;                // the same kernels as surface points in the link frame
};

// One grasp-view pair (g, m): which prototype serves each of its links.
struct GraspView {
  int grasp = -1;
  int view = -1;  // -1 for the registered (A1) model of the grasp
  std::vector<int> links;       // hand link indices with a contact model here
  std::vector<int> prototypes;  // aligned with links: index into GraspModel::prototypes
};

struct DemonstrationRecord {
  std::string name;
  std::string path;  // demonstration.json when learned
  std::string hash;  // content hash of demonstration.json
};

// Wall-clock seconds per stage of the learning that made a model, for reports
// and benchmarks. Not saved: zero in a loaded model.
struct LearnTiming {
  double views = 0.0;           // loading, preparing and describing the views (Sec. 4)
  double contact_models = 0.0;  // Eqs. 10-14, every (link, view, grasp)
  double hand_configs = 0.0;    // Eqs. 25-26, every grasp
  double selection = 0.0;       // Eqs. 15-17
  double distances = 0.0;       // Eqs. 18-22, all pairs of kept models
  double clustering = 0.0;      // affinity propagation (Alg. 1 lines 18-20)
  double prototypes = 0.0;      // Eqs. 23-24
  double total = 0.0;           // the whole of learn_grasp_model(_from_views)
};

struct GraspModel {
  Variant variant;
  std::string hand_urdf;               // path when learned
  std::string hand_hash;               // content hash of the URDF
  std::vector<std::string> link_names;  // the hand's links, by index
  std::vector<std::string> dof_names;   // the hand's actuated joints, in q order
  std::vector<DemonstrationRecord> demonstrations;
  std::vector<ContactModel> contact_models;   // the kept ones (Eq. 17)
  std::vector<int> prototype_of;              // per contact model: its prototype
  std::vector<ContactPrototype> prototypes;
  std::vector<HandConfigModel> hand_configs;  // per demonstration (grasp g)
  // Per demonstration: the approach wrist pose in the grasp wrist frame,
  // X_HgHt = X_WHg^-1 X_WHt, from which the reach-to-grasp path is made.
  std::vector<Pose> approach_offsets;
  std::vector<GraspView> grasp_views;
  nlohmann::json params;                      // the learning parameters, for the record
  std::string program_version;
  // Statistics of learning (candidates before selection, kept, clusters), for reports.
  int candidate_contact_models = 0;
  LearnTiming timing;  // how long learning took, by stage (not saved)

  // The name of demonstration (grasp) g, or nullptr when g names none.
  const std::string* demonstration_name(int g) const {
    return g >= 0 && g < static_cast<int>(demonstrations.size()) ? &demonstrations[static_cast<std::size_t>(g)].name
                                                                 : nullptr;
  }
};

}  // namespace gengrasp
