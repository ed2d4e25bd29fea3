// `gengrasp plan`: ranked grasps for a novel object seen once (Kopicki 2019, Sec. 6).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/param_args.h"
#include "app/progress.h"
#include "core/common/number_list.h"
#include "core/cloud/cloud_filters.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/cloud_stats.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/inference/grasp_io.h"
#include "core/inference/planner.h"
#include "core/learning/model_io.h"
#include "hardware/sim/trial/physics_check.h"

namespace gengrasp::app {
namespace {

struct PlanArgs {
  std::string model, cloud, camera, hand, config, output, workspace, table, up;
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  int threads = 0;
  CommonFlags flags;  // --json, --quiet, --progress
  sim::PhysicsCheckParams check;  // --physics-check K
  std::vector<std::string> check_sets;  // --check-set NAME=VALUE
};

// "x,y,z,..." with exactly n finite numbers; InputError naming the option otherwise.
Eigen::VectorXd parse_numbers(const std::string& text, int n, const std::string& option) {
  const std::vector<double> v = parse_number_list(text, option);
  if (static_cast<int>(v.size()) != n)
    throw InputError(option, "needs " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

int run_plan(const PlanArgs& a) {
  // Refused before any work: a plan written nowhere is seconds of computing thrown away.
  if (a.output.empty() && !a.flags.json) throw InputError("plan", "give -o GRASPS.json or --json (the plan would be written nowhere)");
  PlanParams params;
  if (!a.config.empty()) apply_plan_json(read_json_file(a.config), params, a.config);
  for (const auto& s : a.sets) apply_plan_json(assignment_to_json(s), params, "--set " + s);
  params.seed = a.seed;
  params.threads = a.threads;
  if (!a.workspace.empty()) params.prep.workspace = parse_workspace(a.workspace, "--workspace");
  if (!a.table.empty()) {
    const Eigen::VectorXd t = parse_numbers(a.table, 4, "--table");
    if (t.head<3>().norm() < 1e-9) throw InputError("--table", "a, b, c (the plane's normal) must not all be 0");
    params.prep.table = Eigen::Vector4d(t);
  }
  if (!a.up.empty()) {
    const Eigen::VectorXd u = parse_numbers(a.up, 3, "--up");
    if (u.norm() < 1e-9) throw InputError("--up", "must not be the zero vector");
    params.prep.up = Eigen::Vector3d(u);
  }
  const bool talk = a.flags.talk();
  std::ostream& info = info_stream(talk);
  const Progress progress("plan", show_progress(a.flags.progress, a.flags.quiet));
  sim::PhysicsCheckParams check = a.check;
  for (const std::string& s : a.check_sets) apply_field_assignment(sim::physics_check_fields(check), s, "--check-set");

  const GraspModel model = load_grasp_model(a.model);
  const std::string urdf = a.hand.empty() ? model.hand_urdf : a.hand;
  if (!std::filesystem::exists(urdf))
    throw InputError(a.model, "names hand " + urdf + ", which is not there (give --hand URDF)");
  HandLoadOptions ho;
  ho.load_visual_meshes = false;
  const HandModel hand = load_hand(urdf, ho);
  CloudLoadOptions co;
  if (!a.camera.empty()) {
    const Pose X_WC = parse_pose(a.camera, "--camera");
    if (!is_rigid(X_WC.matrix())) throw InputError("--camera", "is not a rigid transform");
    co.X_WC = X_WC;
  }
  const PointCloud view = load_cloud(a.cloud, co);
  if (!view.empty() && fraction_in_front_of_camera(view) == 0.0)
    std::cerr << "gengrasp: warning: " << a.cloud << ": the camera pose (VIEWPOINT or --camera) puts every "
              << "point behind the camera; normals will face away from it (is the pose inverted or in another "
              << "frame?)\n";
  info << "planning with " << a.model << " (" << describe(model.variant) << ", " << model.prototypes.size()
       << " prototypes, " << model.grasp_views.size() << " grasp-view pairs) on " << a.cloud << "\n";
  progress.say("planning on " + std::to_string(view.size()) + " points (H1 " + std::to_string(params.initial_grasps) +
               ", K " + std::to_string(params.annealing.steps) + ")");
  PlanResult r = plan_grasps(model, hand, view, params, progress.callback());
  nlohmann::json checked;
  if (check.candidates > 0 && !r.candidates.empty()) {
    sim::TrialParams tp;  // the protocol the grasp will be judged by, with the motion the planner checked
    tp.reach_style = motion::planned_reach_style(params.experts.open_reach);
    progress.say("physics check: the best " + std::to_string(check.candidates) + " on a stand-in built from the view");
    checked = sim::check_and_rank(r, hand, view.viewpoint(), tp, check, params.seed);
    info << "  physics check: " << checked["summary"].get<std::string>() << "\n";
  }
  for (const std::string& w : r.warnings) std::cerr << "gengrasp: warning: " << a.cloud << ": " << w << "\n";
  if (!r.table) std::cerr << "gengrasp: warning: " << a.cloud << ": no table found; the gate will check the motion "
                          << "against z = 0 of the cloud's frame (give --table where the table is known)\n";
  PlanSources src;
  src.model_path = std::filesystem::absolute(a.model).string();
  src.model_hash = file_hash(a.model);
  src.hand_urdf = std::filesystem::absolute(urdf).string();
  src.hand_hash = file_hash(urdf);
  src.cloud_path = std::filesystem::absolute(a.cloud).string();
  src.cloud_hash = file_hash(a.cloud);
  src.X_WC = view.X_WC;
  nlohmann::json out = grasps_to_json(r, model, hand, params, src);
  if (!checked.is_null()) out["physics_check"] = checked;
  if (!a.output.empty()) write_file_atomic(a.output, out.dump(2) + "\n");
  if (a.flags.json) {
    std::cout << out.dump(2) << "\n";
  } else if (talk) {
    const auto& t = r.timing;
    std::cout << "timing: preparation " << t.preparation << " s, query densities " << t.query_densities
              << " s, generation " << t.generation << " s, optimisation " << t.optimisation << " s, total " << t.total
              << " s\n";
    for (size_t i = 0; i < std::min<size_t>(5, r.candidates.size()); ++i) {
      const auto& c = r.candidates[i];
      const auto p = c.X_WH.translation();
      std::cout << "  #" << c.rank << "  log L " << c.log_likelihood << "  wrist (" << p.x() << ", " << p.y() << ", "
                << p.z() << ")  penetration " << c.max_penetration * 1000 << " mm  demo '"
                << out["candidates"][i]["grasp_view"]["demonstration"].get<std::string>() << "'\n";
    }
    if (!a.output.empty()) std::cout << "wrote " << r.candidates.size() << " candidates to " << a.output << "\n";
  }
  if (r.candidates.empty()) {
    std::cerr << "gengrasp plan: no collision-free grasp found\n";
    return 3;
  }
  return 0;
}

}  // namespace

void register_plan_command(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* cmd = app.add_subcommand("plan", "Ranked grasps for a novel object seen from one view (Sec. 6)");
  cmd->add_option("--model", a->model, "Grasp model from `gengrasp train`")->required();
  cmd->add_option("--cloud", a->cloud, "The test view (PCD, PLY or depth image)")->required();
  cmd->add_option("--camera", a->camera, "Camera pose x,y,z,qw,qx,qy,qz (default: the cloud's VIEWPOINT)");
  cmd->add_option("--hand", a->hand, "Hand URDF (default: the model's)");
  cmd->add_option("--workspace", a->workspace,
                  "Crop box x0,y0,z0,x1,y1,z1 in the cloud's frame [m] before the table and the object are found");
  cmd->add_option("--table", a->table,
                  "The table a,b,c,d (a x + b y + c z + d = 0 in the cloud's frame, metres) instead of the plane fit");
  cmd->add_option("--up", a->up,
                  "Up x,y,z in the cloud's frame: orients the table, and a fitted plane tilted over 30 deg from it is "
                  "not the table");
  cmd->add_option("--config", a->config, "JSON file of planning parameters");
  cmd->add_option("--set", a->sets, "Override one parameter, e.g. --set initial_grasps=20000 (repeatable)");
  cmd->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("-o,--output", a->output, "GRASPS.json to write");
  add_common_flags(cmd, a->flags, "GRASPS.json", true);
  add_package_path_flag(cmd);
  cmd->add_option("--physics-check", a->check.candidates,
                  "Try the best K candidates on a stand-in built from the view (MuJoCo) and rank first the first "
                  "that holds there (0: the likelihood's order)")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_option("--check-set", a->check_sets,
                  "Override a physics-check parameter, e.g. --check-set proxy.density=300 (repeatable)");
  cmd->callback([a] { set_exit_code(run_plan(*a)); });
}

}  // namespace gengrasp::app
