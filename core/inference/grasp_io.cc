#include "core/inference/grasp_io.h"

#include <cmath>

#include "core/cloud/cloud_stats.h"
#include "core/common/error.h"
#include "core/common/param_fields.h"
#include "core/learning/view_param_fields.h"

namespace gengrasp {

using nlohmann::json;

namespace {

std::vector<ParamField> plan_fields(PlanParams& p) {
  std::vector<ParamField> fields = view_prep_fields(p.prep, "the test view");
  append_fields(fields, feature_fields(p.features));
  append_fields(fields, model_distance_fields(p.distance));
  append_fields(fields, {
      field("query.kernels", p.query.kernels, "N_Q kernels per query density", 1, 100000),
      field("query.phi", p.query.phi, "new-evaluation sharpness on d_dd / cap", 0.0, 1e4),
      field("query.divergence_kernels", p.query.divergence_kernels, "prototype kernels estimating d_dd", 1, 10000),
      field("query.rejection_tries", p.query.rejection_tries, "draws of u ~ M(u | r) per v", 1, 10000),
      field("query.sigma_p", p.query.sigma_p, "query kernel position bandwidth [m]", 1e-5, 0.1),
      field("query.rotation_sigma", p.query.rotation_sigma, "query kernel orientation bandwidth [rad]", 1e-3, 3.2),
      field("query.cutoff_position_sigmas", p.query.cutoff_position_sigmas, "query evaluation cut-off [sigma_p]", 0.5, 100.0),
      field("query.cutoff_orientation_log", p.query.cutoff_orientation_log, "query orientation cut-off [log]", 0.1, 1000.0),
      field("initial_grasps", p.initial_grasps, "H^1 initial grasps", 1, 500000),
      field("annealing.steps", p.annealing.steps, "K annealing steps", 1, 100000),
      field("annealing.keep_fraction", p.annealing.keep_fraction, "fraction kept at selection steps", 1e-6, 1.0),
      field("annealing.position_step", p.annealing.position_step, "wrist step at the start [m]", 0.0, 0.5),
      field("annealing.rotation_step", p.annealing.rotation_step, "wrist rotation step at the start [rad]", 0.0, 3.2),
      field("annealing.joint_step", p.annealing.joint_step, "joint step at the start [rad]", 0.0, 3.2),
      field("annealing.final_scale", p.annealing.final_scale, "step scale at step K", 0.0, 10.0),
      field("annealing.temperature", p.annealing.temperature, "Metropolis temperature", 1e-9, 1e6),
      field("annealing.early_rejection", p.annealing.early_rejection, "stop evaluating a proposal once bounds prove its rejection (same result)"),
      field("experts.log_query_floor", p.experts.log_query_floor, "floor of log Q per link", -1e4, 0.0),
      field("experts.collision_weight", p.experts.collision_weight, "collision expert weight", 0.0, 1e6),
      field("experts.collision_scale", p.experts.collision_scale, "collision expert depth scale [m]", 1e-6, 1.0),
      field("experts.path_samples", p.experts.path_samples, "wrist poses checked along the reach", 1, 1000),
      field("experts.open_reach", p.experts.open_reach, "the fingers keep the pre-shape on the reach and shape at the grasp pose (the motion checked and run)"),
      field("experts.shape_samples", p.experts.shape_samples, "finger configurations checked while shaping at the grasp pose", 1, 1000),
      field("experts.check_squeeze", p.experts.check_squeeze, "the squeeze configuration is checked against the table"),
      field("experts.mirror_unseen", p.experts.mirror_unseen, "collision expert also sees the visible points mirrored to the unseen side"),
      field("experts.table_clearance", p.experts.table_clearance, "paths closer to the table are pruned [m]", 0.0, 0.1),
      field("experts.squeeze_gamma", p.experts.squeeze_gamma, "squeeze: gamma past the grasp (Eq. 25)", -5.0, 5.0),
      field("candidates_out", p.candidates_out, "ranked candidates written", 1, 10000),
      field("candidates_per_demonstration", p.candidates_per_demonstration, "beyond candidates_out, the best of each demonstration until it has this many written", 0, 1000),
      field("reserve_max_contacts", p.reserve_max_contacts, "grasp-view pairs of at most this many contact models rank after all others, as a reserve (0: none)", 0, 1000),
      field("reserve_candidates", p.reserve_candidates, "reserve candidates written, beyond the others", 0, 1000),
      field("seed", p.seed, "random seed"),
  });
  return fields;
}

json traj_point_json(const TrajectoryPoint& t, const HandModel& hand) {
  json joints = json::object();
  for (int i = 0; i < hand.num_dof(); ++i) joints[hand.dof_names()[static_cast<size_t>(i)]] = t.q[i];
  return {{"label", t.label}, {"wrist", pose_to_json(t.X_WH)}, {"joints", joints}};
}

}  // namespace

json plan_params_json(const PlanParams& p_in) {
  PlanParams p = p_in;
  json j = fields_to_json(plan_fields(p));
  j["annealing"]["selection_steps"] = p.annealing.selection_steps;
  return j;
}

void apply_plan_json(const json& j_in, PlanParams& p, const std::string& source) {
  json j = j_in;
  if (j.contains("annealing") && j["annealing"].contains("selection_steps")) {
    const json& s = j["annealing"]["selection_steps"];
    if (!s.is_array() || s.size() > 1000)
      throw InputError(source, "\"annealing.selection_steps\" must be an array of at most 1000 step numbers");
    p.annealing.selection_steps.clear();
    for (const auto& v : s) {
      if (!v.is_number_integer()) throw InputError(source, "\"annealing.selection_steps\" must hold integers");
      if (v.get<double>() < 0 || v.get<double>() > 100000)
        throw InputError(source, "\"annealing.selection_steps\" must hold step numbers in [0, 100000], got " + v.dump());
      p.annealing.selection_steps.push_back(v.get<int>());
    }
    j["annealing"].erase("selection_steps");
  }
  apply_fields_json(plan_fields(p), j, source);
}

// The supporting plane the view's fit found, its normal turned towards the object (the
// side the hand works on), so that the approval gate checks the motion against the real table
// of a camera-frame scan and not against z = 0.
json table_json(const PlanResult& result, const PlanParams& params) {
  if (!result.table || !result.table->found) return {{"found", false}};
  Eigen::Vector4d plane = result.table->coefficients;
  plane /= plane.head<3>().norm();
  const CloudStats object = compute_stats(result.object);
  if (object.finite > 0 && plane.head<3>().dot(object.centroid) + plane[3] < 0) plane = -plane;
  return {{"found", true},
          {"plane", {plane[0], plane[1], plane[2], plane[3]}},
          {"up", {plane[0], plane[1], plane[2]}},
          {"inliers", result.table->inliers.size()},
          {"source", params.prep.table ? "given" : "view"}};
}

json grasps_to_json(const PlanResult& result, const GraspModel& model, const HandModel& hand,
                    const PlanParams& params, const PlanSources& src) {
  json cands = json::array();
  for (const RankedGrasp& g : result.candidates) {
    json joints = json::object();
    for (int i = 0; i < hand.num_dof(); ++i) joints[hand.dof_names()[static_cast<size_t>(i)]] = g.q[i];
    json traj = json::array();
    for (const auto& t : g.trajectory) traj.push_back(traj_point_json(t, hand));
    json links = json::array();
    for (const auto& l : g.links)
      links.push_back({{"link", hand.link(l.link).name}, {"prototype", l.prototype}, {"log_query", l.log_query}});
    const GraspView& gv = model.grasp_views[static_cast<size_t>(g.grasp_view)];
    const std::string* name = model.demonstration_name(gv.grasp);
    const std::string demo = name ? *name : "";
    cands.push_back({{"rank", g.rank},
                     {"log_likelihood", g.log_likelihood},
                     {"wrist", pose_to_json(g.X_WH)},
                     {"joints", joints},
                     {"trajectory", traj},
                     {"experts", {{"collision", g.log_collision}, {"hand_config", g.log_hand_config},
                                  {"query", g.log_query}, {"query_exponent", g.query_exponent},
                                  {"max_penetration_m", g.max_penetration}}},
                     {"links", links},
                     {"grasp_view", {{"index", g.grasp_view}, {"grasp", gv.grasp}, {"demonstration", demo}, {"view", gv.view}}},
                     {"seed_link", g.seed_link >= 0 ? hand.link(g.seed_link).name : ""}});
    if (g.reserve) cands.back()["reserve"] = true;
  }
  const PlanTiming& t = result.timing;
  const PlanStats& s = result.stats;
  return {{"format", "gengrasp-grasps"},
          {"version", 1},
          {"candidates", cands},
          {"timing_s", {{"preparation", t.preparation}, {"query_densities", t.query_densities},
                        {"generation", t.generation}, {"optimisation", t.optimisation},
                        {"selection", t.selection}, {"total", t.total}}},
          {"cpu_s", {{"query_densities", t.cpu_query_densities}, {"generation", t.cpu_generation},
                     {"optimisation", t.cpu_optimisation}}},
          {"stats", {{"view_points", s.view_points}, {"object_points", s.object_points}, {"features", s.features},
                     {"query_densities", s.query_densities}, {"empty_query_densities", s.empty_query_densities},
                     {"generated", s.generated}, {"table_pruned", s.table_pruned},
                     {"proposals", s.proposals}, {"early_rejections", s.early_rejections}, {"link_terms", s.link_terms}}},
          {"params", plan_params_json(params)},
          {"seed", params.seed},
          {"variant", describe(model.variant)},
          {"model", {{"path", src.model_path}, {"hash", src.model_hash}, {"variant", describe(model.variant)}}},
          {"hand", {{"urdf", src.hand_urdf}, {"hash", src.hand_hash}, {"dof_names", hand.dof_names()}}},
          {"cloud", {{"path", src.cloud_path}, {"hash", src.cloud_hash}, {"camera", pose_to_json(src.X_WC)}}},
          {"table", table_json(result, params)}};
}

std::optional<Eigen::Vector4d> table_plane_of(const json& j, const std::string& path) {
  if (!j.contains("table") || !j["table"].is_object()) return std::nullopt;
  const json& t = j["table"];
  if (t.contains("found") && !(t["found"].is_boolean() && t["found"].get<bool>())) return std::nullopt;
  if (!t.contains("plane") || !t["plane"].is_array() || t["plane"].size() != 4)
    throw InputError(path, "'table.plane' must be 4 numbers a, b, c, d (a x + b y + c z + d = 0)");
  Eigen::Vector4d plane;
  for (int i = 0; i < 4; ++i) {
    if (!t["plane"][i].is_number() || !std::isfinite(t["plane"][i].get<double>()))
      throw InputError(path, "'table.plane' holds a value that is not a finite number");
    plane[i] = t["plane"][i].get<double>();
  }
  const double norm = plane.head<3>().norm();
  if (!(norm > 1e-9)) throw InputError(path, "'table.plane' has no normal (a = b = c = 0)");
  return Eigen::Vector4d(plane / norm);
}

}  // namespace gengrasp
