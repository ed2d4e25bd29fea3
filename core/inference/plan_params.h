// Parameters of grasp inference (Sec. 6, Alg. 2, Kopicki 2019), the paper's
// values as defaults (its Table 6). One struct read by the command line
// (--set NAME=VALUE), config files and the viewer.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"
#include "core/hand/hand_model.h"
#include "core/inference/surface_lookup.h"
#include "core/learning/model_distance.h"

namespace gengrasp {

struct QueryDensityParams {
  int kernels = 5000;            // N_Q per prototype
  // New evaluation (A3-A6): w = exp(-phi d_dd / cap), d_dd (Eq. 21) made
  // dimensionless by ModelDistanceParams::cap(), so phi is unit-free. The
  // paper's phi = 1 multiplies d_dd in its own units; Golem's effective value
  // is about 200 against a capped, normalised d_dd. 30 separates surfaces that
  // fit (d_dd/cap ~ 0.05) from those that do not (~0.5) by e^-13.
  double phi = 30.0;
  int divergence_kernels = 100;  // prototype kernels used to estimate d_dd (a fixed random subset)
  int rejection_tries = 64;      // tries to draw u ~ M(u | r) by rejection before drawing a new v
  double sigma_p = 0.005;        // query kernel position bandwidth [m]
  double rotation_sigma = 0.3;   // query kernel orientation bandwidth [rad] (as a vMF concentration)
  SurfaceLookupParams lookup;    // distance field over the test surface
  // Evaluation cut-offs of query densities (each factor of a skipped kernel is
  // below e^-4.5, about 1% of its peak): the annealing loop evaluates them
  // hundreds of thousands of times, so they are tighter than the e^-8 default.
  double cutoff_position_sigmas = 3.0;
  double cutoff_orientation_log = 4.5;
};

struct AnnealingParams {
  int steps = 500;                         // K
  std::vector<int> selection_steps = {1, 50};  // rank all candidates and keep the best fraction
  double keep_fraction = 0.1;              // 10%
  // Step sizes at the start; they fall linearly to final_scale of these by step K.
  double position_step = 0.005;            // m
  double rotation_step = 0.05;             // rad
  double joint_step = 0.03;                // rad
  double final_scale = 0.1;
  // Acceptance: exp(delta log L / (temperature * scale)), the scale falling with the steps.
  double temperature = 0.05;
  // Reject a proposal as soon as bounds on its unevaluated link terms prove
  // the Metropolis rule will reject it (planner.cc, proposal_objective). The
  // result is the same bit for bit; false evaluates every proposal in full.
  bool early_rejection = true;
};

struct ExpertParams {
  // Floor on log Q_l for a link far from every query kernel, so annealing can
  // move it back instead of seeing -infinity.
  double log_query_floor = -40.0;
  // Soft collision expert L_W (Eq. 35): log L_W = -weight (exp(depth / scale) - 1),
  // depth = deepest penetration of any link through the object's points along
  // the reach-to-grasp path.
  double collision_weight = 5.0;
  double collision_scale = 0.004;  // m
  int path_samples = 5;            // wrist poses checked along the reach, pre-grasp to grasp
  // The motion checked is the motion the hand runs (hardware/motion/motion.h):
  // open reach (the fingers keep the pre-shape along the wrist path, then shape
  // to the grasp at the grasp pose) or, false, the fingers moving with the wrist.
  bool open_reach = true;
  int shape_samples = 3;           // finger configurations checked while shaping (open reach)
  bool check_squeeze = true;       // the squeeze configuration is checked against the table
  // The collision expert also sees the visible points mirrored to the object's
  // unseen side (unseen_side.h), so a reach through its back costs too. Off:
  // on the 11 evaluation objects it did not raise the success rate (README).
  bool mirror_unseen = false;
  double table_clearance = 0.002;  // m: paths passing closer to the table are pruned
  // Squeeze configuration: h_c(gamma) past the grasp (Eq. 25; the paper's
  // range is |gamma| <= beta = 1): the fingers are driven this far past the
  // grasp and stop where they meet the object, pressing with at most the
  // hand's joint efforts. -1.0 rather than -0.6: with A4 on ten demonstrations
  // the rank-1 grasp lifted 13 rather than 10 of the 16 validation objects and
  // 35 rather than 26 of the 48 tuning objects, the top 10 candidates 62%
  // rather than 46% (README); power grasps slipped on the lift when the thumb
  // stopped short of the object.
  // Deeper (-1.5, -2.5) drove more fingers into the table and lifted fewer.
  double squeeze_gamma = kDefaultSqueezeGamma;  // -1.0
};

struct PlanParams {
  ViewPrepParams prep;             // test view preparation (plane removal, cluster, 3 mm voxels)
  FeatureParams features;          // descriptor set from the model's variant
  ModelDistanceParams distance;    // Eq. 18-20 weights for d_dd
  QueryDensityParams query;        // Alg. 2
  int initial_grasps = 50000;      // H^1
  AnnealingParams annealing;       // Eq. 34
  ExpertParams experts;            // Eqs. 35-36
  int candidates_out = 20;         // ranked candidates written
  // ... and beyond them, in rank order, the best of each demonstration until
  // it has this many written (0: none; gives the physics check other types).
  int candidates_per_demonstration = 0;
  // Grasp-view pairs of at most this many contact models are a reserve (0: none): Eq. 16 keeps
  // such views only through selection.zeta_fallback, for a grasp none of whose views has more
  // (the bundled `rim`). Their likelihood is not comparable (Eq. 36's exponent N_max / N_gm
  // inflates few-contact views), so their candidates rank after every other one, and only the
  // best reserve_candidates of them are written, flagged "reserve": the physics check tries them
  // when none of the best held.
  int reserve_max_contacts = 0;
  int reserve_candidates = 3;
  std::uint64_t seed = 1;
  int threads = 0;                 // 0: all hardware threads
  PlanParams();
};

}  // namespace gengrasp
