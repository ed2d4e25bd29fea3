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

// The table plane (n.p + d = 0, unit n towards the object) of a GRASPS.json or an approval
// record (which copies it): its "table" when it holds a plane (GRASPS.json: when "found"),
// otherwise none. Throws InputError naming `path` for a malformed plane.
std::optional<Eigen::Vector4d> table_plane_of(const nlohmann::json& grasps_or_record, const std::string& path);

}  // namespace gengrasp
