// `gengrasp evaluate`: success rates in simulation. For each test scene: settle the object, see it
// once with the simulated depth camera, plan with the model, try the best grasp(s) in the MuJoCo
// trial (simulation.md), and tabulate lift and robust success. This is the experiment behind the
// README's results table; it tries grasps directly in simulation (like `sim trial`), so it is for
// experiments, never for a real hand (that goes through `approve` and `execute`).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/param_args.h"
#include "app/progress.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "core/inference/grasp_io.h"
#include "core/inference/planner.h"
#include "core/inference/self_training.h"
#include "core/learning/demonstration.h"
#include "core/learning/model_io.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/experiment/failure_class.h"
#include "hardware/experiment/testset.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_check.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::app {
namespace fs = std::filesystem;
namespace {

struct EvaluateArgs {
  std::string model, config, output, learn;
  std::vector<std::string> scenes, testsets, sets;
  int tries = 1;  // candidates tried per scene, best first; success at rank 1 is the headline
  int camera = 0;
  std::uint64_t seed = 1;
  int threads = 0;
  sim::PhysicsCheckParams check;  // --physics-check K: the best K also tried on the view's stand-in
  std::vector<std::string> check_sets;  // --check-set NAME=VALUE
  std::string proxy_records;            // --proxy-records DIR: TRIAL.json of each stand-in trial
  CommonFlags flags;                    // --json (the report), --quiet, --progress
  // Evaluate tries the likelihood's order unless asked; when asked, it records every candidate's
  // stand-in outcome (--check-set try_all=false: only until one holds, as plan does).
  EvaluateArgs() { check.candidates = 0, check.try_all = true; }
};

// "dir/bottle.json" -> "bottle"; "sets/paper49.json#mug1_upright" -> "mug1_upright".
std::string scene_label(const std::string& s) {
  const auto hash = s.rfind('#');
  return hash == std::string::npos ? fs::path(s).stem().string() : s.substr(hash + 1);
}

// Autonomous training (Sec. 7, Exp. 3): the lifting grasp and its single view as a demonstration.
std::string save_self_demonstration(const std::string& dir, const std::string& scene_path, const std::string& object,
                                    const hardware::Capture& cap, const RankedGrasp& g, const HandModel& hand) {
  SelfDemonstrationSource src;
  src.name = "self-" + scene_label(scene_path);
  src.folder = fs::absolute(fs::path(dir) / src.name).lexically_normal().string();
  src.view_path = src.folder + "/view0.pcd";
  src.X_WC = cap.cloud.X_WC;
  src.object_name = object;
  fs::create_directories(src.folder);
  PcdWriteOptions compressed;
  compressed.encoding = PcdEncoding::kBinaryCompressed;
  save_pcd(src.view_path, cap.cloud, compressed);
  save_demonstration(demonstration_from_grasp(g, hand, src));
  return src.folder;
}

// What the planner knew when it ranked a candidate: the terms of Eq. 36 and the reach it checked,
// recorded with the trial's outcome so that a ranking can be studied against success.
nlohmann::json ranking_terms(const RankedGrasp& g) {
  nlohmann::json t = {{"log_collision", g.log_collision},     {"log_hand_config", g.log_hand_config},
                      {"log_query", g.log_query},             {"query_exponent", g.query_exponent},
                      {"max_penetration", g.max_penetration}, {"link_terms", g.links.size()}};
  if (!g.trajectory.empty()) {
    const Eigen::Vector3d d = g.X_WH.translation() - g.trajectory.front().X_WH.translation();
    if (d.norm() > 1e-9) t["approach_W"] = {d.normalized().x(), d.normalized().y(), d.normalized().z()};
  }
  return t;
}

// The physics check (physics_check.h) on this plan: which candidate it chose, what each tried
// candidate did on the stand-in, and what the chosen one does on the real object.
nlohmann::json physics_check_json(const std::string& scene_path, const PlanResult& plan, const HandModel& hand,
                                  const hardware::Capture& cap,
                                  const sim::Scene& scene, const sim::ObjectModel& object,
                                  const sim::SettledObject& settled, const sim::TrialParams& tp,
                                  const nlohmann::json& row, const EvaluateArgs& a) {
  sim::PhysicsCheckParams cp = a.check;
  cp.record = !a.proxy_records.empty();
  const sim::PhysicsCheck c = sim::physics_check(plan, hand, cap.cloud.viewpoint(), tp, cp, scene.seed);
  if (cp.record) {
    fs::create_directories(a.proxy_records);
    for (std::size_t k = 0; k < c.outcomes.size(); ++k) {
      TrialRecord rec = sim::make_trial_record(c.outcomes[k], c.proxy.scene, c.proxy.object, hand,
                                               fs::absolute(hand.source_path()).string());
      const fs::path f = fs::path(a.proxy_records) / (scene_label(scene_path) + "_rank" + std::to_string(c.tried[k] + 1) + ".TRIAL.json");
      write_file_atomic(f.string(), trial_record_to_json(rec).dump() + "\n");
    }
  }
  nlohmann::json j = {{"chosen_rank", c.chosen + 1}, {"held", c.held}, {"seconds", c.seconds},
                      {"front_pieces", c.front_pieces}, {"back_pieces", c.back_pieces}, {"mass", c.proxy_mass},
                      {"proxy", nlohmann::json::array()}};
  const nlohmann::json record = sim::physics_check_json(c, cp);
  j["primitive"] = record["proxy_primitive"];
  j["primitive_fits"] = record["primitive_fits"];
  // What a candidate does on the real object: the row's trial when it was tried, else tried here
  // (so every candidate the check tried can be compared with the real outcome).
  auto real = [&](int k) {
    if (k < static_cast<int>(row["trials"].size())) {
      const nlohmann::json& t = row["trials"][static_cast<std::size_t>(k)];
      return std::make_pair(t["lift_success"].get<bool>(), t["robust_success"].get<bool>());
    }
    const RankedGrasp& g = plan.candidates[static_cast<std::size_t>(k)];
    const sim::TrialOutcome out = sim::run_trial(scene, object, settled, hand, motion::grasp_from_ranked(g, "checked"), scene.seed, tp);
    return std::make_pair(out.lift_success, out.robust_success);
  };
  for (std::size_t k = 0; k < c.outcomes.size(); ++k) {
    const int rank_index = c.tried[k];
    const auto [real_lift, real_robust] = real(rank_index);
    j["proxy"].push_back({{"rank", rank_index + 1},
                          {"demonstration", plan.candidates[static_cast<std::size_t>(rank_index)].demonstration},
                          {"lift", c.outcomes[k].lift_success}, {"robust", c.outcomes[k].robust_success},
                          {"failure", sim::failure_class(c.outcomes[k])}, {"outcome", sim::outcome_json(c.outcomes[k])},
                          {"real_lift", real_lift}, {"real_robust", real_robust}});
    if (rank_index == c.chosen) j["lift_success"] = real_lift, j["robust_success"] = real_robust;
  }
  if (!j.contains("lift_success") && !plan.candidates.empty()) {
    const auto [real_lift, real_robust] = real(c.chosen);
    j["lift_success"] = real_lift;
    j["robust_success"] = real_robust;
  }
  return j;
}

nlohmann::json evaluate_scene(const std::string& scene_path, const sim::Scene& scene, const GraspModel& model,
                              const HandModel& hand, const PlanParams& params, const EvaluateArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (a.camera < 0 || a.camera >= static_cast<int>(scene.cameras.size()))
    throw InputError(scene_path, "has no camera " + std::to_string(a.camera));
  const sim::ObjectModel object = sim::build_object(scene.object);
  const sim::SettledObject settled = sim::settle_object(scene, object);
  const hardware::Capture cap = hardware::capture_view(scene, object, settled, a.camera);
  const PlanResult plan = plan_grasps(model, hand, cap.cloud, params);
  nlohmann::json row = {{"scene", scene_path}, {"object", object.name}, {"candidates", plan.candidates.size()},
                        {"plan_s", plan.timing.total}};
  row["lift_success"] = false;
  row["robust_success"] = false;
  row["first_lift_rank"] = nullptr;
  sim::TrialParams tp;  // the motion the planner checked
  tp.reach_style = motion::planned_reach_style(params.experts.open_reach);
  for (int k = 0; k < std::min<int>(a.tries, static_cast<int>(plan.candidates.size())); ++k) {
    const RankedGrasp& g = plan.candidates[static_cast<size_t>(k)];
    const sim::TrialOutcome out = sim::run_trial(
        scene, object, settled, hand, motion::grasp_from_ranked(g, scene_path + " rank " + std::to_string(k + 1)),
        scene.seed, tp);
    nlohmann::json t = sim::outcome_json(out);
    t["rank"] = k + 1;
    t["log_likelihood"] = g.log_likelihood;
    t["terms"] = ranking_terms(g);
    if (g.grasp_view >= 0 && g.grasp_view < static_cast<int>(model.grasp_views.size())) {
      const GraspView& gv = model.grasp_views[static_cast<size_t>(g.grasp_view)];
      t["grasp_view"] = {{"grasp", gv.grasp}, {"view", gv.view}};
      if (const std::string* name = model.demonstration_name(gv.grasp)) t["demonstration"] = *name;
    }
    row["trials"].push_back(t);
    if (k == 0) {
      row["lift_success"] = out.lift_success;
      row["robust_success"] = out.robust_success;
      row["object_rise_m"] = out.object_rise_m;
    }
    if (out.lift_success && row["first_lift_rank"].is_null()) {
      row["first_lift_rank"] = k + 1;
      if (!a.learn.empty()) row["self_demonstration"] = save_self_demonstration(a.learn, scene_path, object.name, cap, g, hand);
    }
  }
  if (a.check.candidates > 0) row["physics_check"] = physics_check_json(scene_path, plan, hand, cap, scene, object, settled, tp, row, a);
  row["total_s"] = seconds_since(t0);
  return row;
}

int run_evaluate(const EvaluateArgs& args) {
  EvaluateArgs a = args;
  // Refused before any work: minutes of trials whose results would be shown nowhere.
  if (a.flags.quiet && !a.flags.json && a.output.empty() && a.learn.empty())
    throw InputError("evaluate", "--quiet with neither -o REPORT.json, --json nor --learn DIR (the results would go nowhere)");
  std::ostream& info = info_stream(a.flags.talk());
  const Progress progress("evaluate", show_progress(a.flags.progress, a.flags.quiet));
  for (const std::string& s : a.check_sets) apply_field_assignment(sim::physics_check_fields(a.check), s, "--check-set");
  PlanParams params;
  if (!a.config.empty()) apply_plan_json(read_json_file(a.config), params, a.config);
  for (const auto& s : a.sets) apply_plan_json(assignment_to_json(s), params, "--set " + s);
  params.seed = a.seed;
  params.threads = a.threads;
  const GraspModel model = load_grasp_model(a.model);
  if (!fs::exists(model.hand_urdf)) throw InputError(a.model, "names hand " + model.hand_urdf + ", which is not there");
  const HandModel hand = load_hand(model.hand_urdf);

  nlohmann::json report = {{"model", fs::absolute(a.model).string()}, {"variant", describe(model.variant)},
                           {"seed", a.seed}, {"tries", a.tries}, {"params", plan_params_json(params)}};
  if (a.check.candidates > 0) report["physics_check_params"] = fields_to_json(sim::physics_check_fields(a.check));
  int lifted = 0, robust = 0, lifted_any = 0, checked_lifted = 0, checked_robust = 0;
  // Scenes named on the command line, then every case of every test set.
  std::vector<std::pair<std::string, sim::Scene>> scenes;
  for (const std::string& s : a.scenes) scenes.emplace_back(s, sim::load_scene(s));
  for (const std::string& t : a.testsets)
    for (const sim::TestCase& c : sim::load_testset(t).cases) scenes.emplace_back(t + "#" + c.name, c.scene);
  if (scenes.empty()) throw InputError("evaluate", "needs a SCENE or a --testset");
  const int n = static_cast<int>(scenes.size());
  progress.say(std::to_string(n) + " case(s), the best " + std::to_string(a.tries) + " grasp(s) tried on each");
  info << std::left << std::setw(28) << "scene" << std::setw(18) << "object" << std::setw(8) << "lift"
       << std::setw(8) << "robust" << std::setw(12) << "rise [cm]" << "first lift (rank)\n";
  int done = 0;
  for (const auto& [s, scene] : scenes) {
    progress.say("case " + std::to_string(done + 1) + "/" + std::to_string(n) + ": " + scene_label(s) +
                 ": settling, seeing, planning, trying");
    const nlohmann::json row = evaluate_scene(s, scene, model, hand, params, a);
    lifted += row["lift_success"].get<bool>();
    robust += row["robust_success"].get<bool>();
    lifted_any += !row["first_lift_rank"].is_null();
    if (row.contains("physics_check")) {
      checked_lifted += row["physics_check"].value("lift_success", false);
      checked_robust += row["physics_check"].value("robust_success", false);
    }
    ++done;
    const std::string outcome = row["robust_success"].get<bool>() ? "robust"
                                : row["lift_success"].get<bool>() ? "lifted"
                                                                  : "not lifted";
    progress.step(done, n, scene_label(s) + ": " + outcome + " | lifted " + std::to_string(lifted) + " of " +
                               std::to_string(done) + ", robust " + std::to_string(robust));
    info << std::left << std::setw(28) << scene_label(s) << std::setw(18) << row["object"].get<std::string>()
         << std::setw(8) << (row["lift_success"].get<bool>() ? "yes" : "no") << std::setw(8)
         << (row["robust_success"].get<bool>() ? "yes" : "no") << std::setw(12) << std::fixed << std::setprecision(1)
         << 100.0 * row.value("object_rise_m", 0.0)
         << (row["first_lift_rank"].is_null() ? std::string("-") : std::to_string(row["first_lift_rank"].get<int>()))
         << "\n"
         << std::defaultfloat;
    report["scenes"].push_back(row);
  }
  report["summary"] = {{"scenes", n}, {"lifted", lifted}, {"robust", robust}, {"lifted_within_tries", lifted_any}};
  if (a.check.candidates > 0) {
    report["summary"]["checked_lifted"] = checked_lifted;
    report["summary"]["checked_robust"] = checked_robust;
  }
  info << "best grasp lifted " << lifted << " of " << n << " (robust " << robust << "); some grasp of the best "
       << a.tries << " lifted " << lifted_any << " of " << n << "\n";
  if (a.check.candidates > 0)
    info << "chosen by the physics check among the best " << a.check.candidates << ": lifted " << checked_lifted
         << " of " << n << " (robust " << checked_robust << ")\n";
  if (!a.output.empty()) {
    write_file_atomic(a.output, report.dump(2) + "\n");
    info << "report -> " << a.output << "\n";
  }
  if (a.flags.json) std::cout << report.dump(2) << "\n";  // the report -o writes
  return 0;
}

}  // namespace

void register_evaluate_command(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Plan on test scenes seen once and try the grasps in simulation: success rates");
  cmd->add_option("--model", a->model, "Grasp model (from `gengrasp train`)")->required()->check(CLI::ExistingFile);
  cmd->add_option("SCENE", a->scenes, "Test scenes (JSON, see assets/scenes/)")->check(CLI::ExistingFile);
  cmd->add_option("--testset", a->testsets, "Every case of a test set (assets/testsets/*.json); repeatable")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tries", a->tries, "Candidates tried per scene, best first")->capture_default_str()->check(CLI::Range(1, 100));
  cmd->add_option("--physics-check", a->check.candidates,
                  "Also try the best K candidates on a stand-in built from the view (physics_check.h) and report "
                  "what the one it chooses does")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_option("--check-set", a->check_sets,
                  "Override a physics-check parameter, e.g. --check-set proxy.density=300 (repeatable)");
  cmd->add_option("--proxy-records", a->proxy_records,
                  "Write each physics-check trial on the stand-in as DIR/SCENE_rankK.TRIAL.json (gengrasp render trial)");
  cmd->add_option("--camera", a->camera, "The scene's camera that sees the object")->capture_default_str();
  cmd->add_option("--config", a->config, "Planner parameters (JSON, as GRASPS.json's params)");
  cmd->add_option("--set", a->sets, "Override a planner parameter, e.g. --set initial_grasps=5000");
  cmd->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("-o,--output", a->output, "Write the report (JSON)");
  cmd->add_option("--learn", a->learn,
                  "Autonomous training: write each scene's first lifting grasp, with its view, as a demonstration "
                  "into DIR/self-SCENE/ (train on them with `gengrasp train`)");
  add_common_flags(cmd, a->flags, "The report (as -o writes it)", true);
  add_package_path_flag(cmd);
  cmd->callback([a] { set_exit_code(run_evaluate(*a)); });
}

}  // namespace gengrasp::app
