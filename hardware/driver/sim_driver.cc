#include "hardware/driver/sim_driver.h"

#include <cstdio>

#include "core/cloud/cloud_io.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/gate_error.h"

namespace gengrasp::hardware {

SimDriver::SimDriver(const std::string& scene_path, SimDriverParams params)
    : scene_(sim::load_scene(scene_path)), object_(sim::build_object(scene_.object)), params_(std::move(params)) {
  sim::check_placement(scene_, object_);
}

SimDriver::SimDriver(sim::Scene scene, sim::ObjectModel object, std::optional<sim::SettledObject> settled,
                     SimDriverParams params)
    : scene_(std::move(scene)), object_(std::move(object)), settled_(std::move(settled)), params_(std::move(params)) {}

void SimDriver::check_world(const GateTicket& ticket) {
  // An approval bound to a controller was approved for that real hand, not for the simulation.
  if (const std::string controller = approved_controller(ticket.record()); !controller.empty())
    throw GateRefusal("controller_mismatch", ticket.approval_path(),
                      "approved for controller '" + controller +
                          "' only (approve --controller): it runs on that controller over the bridge, not in the "
                          "simulation");
  if (!settled_) settled_ = sim::settle_object(scene_, object_, params_.trial.physics);
  const PointCloud view = load_cloud(ticket.view_path());
  const ViewSceneMatch m = match_view_to_scene(view, scene_, object_, settled_->X_WO, params_.view_binding);
  if (m.points == 0 || m.fraction() < params_.view_binding.min_fraction) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "the approved view is not of this scene: %d of its %d points lie on the scene's object or table "
                  "(within %.0f mm; %.0f%% needed)",
                  m.on_scene, m.points, params_.view_binding.tolerance * 1e3, params_.view_binding.min_fraction * 100);
    throw GateRefusal("scene_mismatch", scene_.path, why);
  }
}

nlohmann::json SimDriver::run(const GateTicket& ticket) {
  if (!settled_) settled_ = sim::settle_object(scene_, object_, params_.trial.physics);
  sim::TrialParams p = params_.trial;
  const TrajectoryTiming& t = ticket.timing();
  p.pregrasp_time = t.pregrasp_time;
  p.reach_speed = t.reach_speed;
  p.min_reach_time = t.min_reach_time;
  p.reach_style = t.reach_style;
  p.shape_time = t.shape_time;
  p.close_time = t.close_time;
  p.close_hold = t.close_hold;
  p.joint_speed_fraction = t.joint_speed_fraction;
  p.default_velocity_limit = t.default_velocity_limit;
  p.pushes = params_.pushes;
  const sim::TrialOutcome o = sim::run_trial(scene_, object_, *settled_, ticket.hand(), ticket.grasp(), seed(), p);
  nlohmann::json j = sim::outcome_json(o, params_.trace);
  j["driver"] = name();
  j["scene"] = scene_.path;
  j["seed"] = seed();
  j["hand"] = ticket.hand().name();
  j["status"] = o.lift_success ? "lifted" : "not lifted";
  return j;
}

nlohmann::json SimDriver::summarise(const nlohmann::json& r) const {
  nlohmann::json s = nlohmann::json::object();
  for (const char* key : {"status", "lift_success", "robust_success", "object_rise_m", "hand_table_contact",
                          "initial_penetration_m", "simulated_time_s"})
    if (r.contains(key)) s[key] = r[key];
  return s;
}

nlohmann::json SimDriver::describe() const { return {{"scene", scene_.path}, {"seed", seed()}}; }

}  // namespace gengrasp::hardware
