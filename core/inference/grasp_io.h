// GRASPS.json: the planner's ranked candidates, self-contained so they can be
// rendered, approved and executed on their own.
//
// {
//   "format": "gengrasp-grasps", "version": 1,
//   "candidates": [{
//     "rank": 1, "log_likelihood": L,                       // log ||L||, Eq. 36
//     "wrist": {"p": [x,y,z], "q": [w,x,y,z]},             // X_WH, world frame
//     "joints": {"NAME": rad, ...},
//     "trajectory": [{"label": "pregrasp"|"grasp"|"squeeze", "wrist": {...}, "joints": {...}}, ...],
//     "experts": {"collision": log L_W, "hand_config": log L_C, "query": log L_Q,
//                 "query_exponent": N_max/N_gm, "max_penetration_m": d},
//     "links": [{"link": NAME, "prototype": l, "log_query": v}, ...],
//     "grasp_view": {"index": i, "grasp": g, "demonstration": NAME, "view": m},
//     "seed_link": NAME
//   }, ...],
//   "timing_s": {"preparation", "query_densities", "generation", "optimisation", "selection", "total"}
//               (selection: the part of optimisation spent ranking),
//   "cpu_s": {"query_densities", "generation", "optimisation"}   (process CPU seconds, all threads),
//   "stats": {"view_points", "object_points", "features", "query_densities", "empty_query_densities",
//             "generated", "table_pruned", "proposals", "early_rejections", "link_terms"},
//   "params": {...}, "seed": N,
//   "model": {"path", "hash", "variant"}, "hand": {"urdf", "hash"}, "cloud": {"path", "hash", "camera": {...}},
//   "table": {"found": true, "plane": [a, b, c, d], "up": [a, b, c], "inliers": N,
//             "source": "view" | "given"}                // the view's fitted (or plan --table's)
//            support plane (a x + b y + c z + d = 0, (a, b, c) a unit normal towards the object),
//            what the planner pruned against and the approval gate checks; {"found": false} without one
// }
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose_json.h"
#include "core/inference/planner.h"

namespace gengrasp {

struct PlanSources {
  std::string model_path, model_hash;
  std::string hand_urdf, hand_hash;
  std::string cloud_path, cloud_hash;
  Pose X_WC = Pose::Identity();
};

nlohmann::json plan_params_json(const PlanParams& p);
void apply_plan_json(const nlohmann::json& j, PlanParams& p, const std::string& source);

nlohmann::json grasps_to_json(const PlanResult& result, const GraspModel& model, const HandModel& hand,
                              const PlanParams& params, const PlanSources& sources);

// --- Reading GRASPS.json back (every reader: the pictures, the simulator, the approval gate) ---

// What a grasp read from a file may hold (issue 19: a joint at 2^31 rad ran a trial for ever).
constexpr double kMaxGraspCoordinate = 100.0;          // m, each wrist coordinate (the gate's workspace is tighter)
// (Joint values: kJointLimitSlack and kMaxWrappingJointValue, core/hand/hand_model.h.)

// A candidate's "links" entry: one link's query term of Eq. 36 and the prototype that scored it.
struct GraspRecordLink {
  std::string link;
  int prototype = -1;
  double log_query = 0.0;
};

// A candidate's "experts": log L_W, log L_C, log L_Q of Eq. 36, L_Q's exponent, the deepest
// penetration found along the path.
struct GraspRecordExperts {
  double collision = 0.0, hand_config = 0.0, query = 0.0, query_exponent = 1.0;
  double max_penetration_m = 0.0;
};

// One candidate of a GRASPS.json as grasps_to_json wrote it.
struct GraspRecord {
  int rank = 0;
  double log_likelihood = 0.0;
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd q;  // in the hand's dof order
  // What older or hand-written files may leave out.
  std::optional<GraspRecordExperts> experts;
  std::string demonstration;  // the grasp-view pair it came from: demonstration, view, grasp
  int view = -1, grasp = -1;
  std::string seed_link;
  std::vector<GraspRecordLink> links;
  std::vector<TrajectoryPoint> trajectory;  // pregrasp -> grasp -> squeeze
  bool reserve = false;  // from a reserve grasp-view pair (PlanParams::reserve_max_contacts)
};

// The file itself: read, and checked to be a GRASPS.json of version 1 with a "candidates" list
// (check_grasps_document). Throws InputError naming `path`.
nlohmann::json read_grasps_file(const std::string& path);
void check_grasps_document(const nlohmann::json& grasps, const std::string& path);

// The candidate of rank `rank` (1 = the first) of a checked GRASPS.json; throws InputError naming
// `path` when there is none.
const nlohmann::json& grasps_candidate(const nlohmann::json& grasps, int rank, const std::string& path);

// The part of a candidate that moves the hand ({"wrist", "joints", "trajectory"}), what an
// approval binds. Every joint of `hand` must be named, finite and within kJointLimitSlack of its
// limits (two turns for a continuous joint); wrist coordinates within kMaxGraspCoordinate; a
// trajectory of at most 1000 points, each {"label", "wrist", "joints"}. Values are not clamped.
// Throws InputError naming `where` and the field.
struct GraspMotionRecord {
  Pose X_WH = Pose::Identity();
  Eigen::VectorXd q;
  std::vector<TrajectoryPoint> trajectory;
};
GraspMotionRecord read_grasp_motion(const nlohmann::json& candidate, const HandModel& hand, const std::string& where);

// A wrist pose {"p": [x, y, z], "q": [w, x, y, z]} ("q" optional), finite, each coordinate
// within kMaxGraspCoordinate; the same rule for hand-written grasp files. Throws InputError naming `at`.
Pose read_grasp_wrist(const nlohmann::json& j, const std::string& at);

// Every candidate of a parsed GRASPS.json for `hand`, sorted by rank (the motion as
// read_grasp_motion reads it; experts, links, grasp view and seed link checked when present).
std::vector<GraspRecord> read_grasps(const nlohmann::json& grasps, const HandModel& hand, const std::string& where);

// The table plane (n.p + d = 0, unit n towards the object) of a GRASPS.json or an approval
// record (which copies it): its "table" when it holds a plane (GRASPS.json: when "found"),
// otherwise none. Throws InputError naming `path` for a malformed plane.
std::optional<Eigen::Vector4d> table_plane_of(const nlohmann::json& grasps_or_record, const std::string& path);

}  // namespace gengrasp
