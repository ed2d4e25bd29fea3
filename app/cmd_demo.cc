// `gengrasp demo`: the whole pipeline on the bundled defaults, end to end:
// teach the bundled demonstrations in simulation, train A4, see a novel object
// once with the simulated depth camera, plan, draw the result headless, have the
// operator approve a grasp in the review window where there is a display (else
// approve the best), try it in simulation through the approval gate, report.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/progress.h"
#include "app/review_window.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/inference/grasp_io.h"
#include "core/inference/planner.h"
#include "core/learning/learner.h"
#include "core/learning/model_io.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/driver/sim_driver.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/gate.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/physics_check.h"
#include "hardware/sim/trial/settle.h"
#include "hardware/teach/teach.h"
#include "render/builders/candidates_builder.h"
#include "render/builders/cloud_builder.h"
#include "render/builders/hand_builder.h"
#include "render/osmesa/osmesa_renderer.h"
#include "render/scene/draw_list.h"
#include "render/viewer/viewer.h"

namespace gengrasp::app {
namespace fs = std::filesystem;

namespace {

struct DemoArgs {
  std::string out = "out/demo";
  std::string test_scene;           // default: assets/scenes/bottle_standing.json
  int initial_grasps = 5000;        // the demo's H^1 (the paper's 50000 is `plan`'s default)
  int steps = 200;                  // the demo's K (the paper's 500)
  int threads = 0;
  std::uint64_t seed = 1;
  bool teach = false;               // teach the bundled specs afresh instead of loading assets/demos/NAME/
  sim::PhysicsCheckParams check;    // --physics-check K (hardware/sim/trial/physics_check.h)
  // The operator's review (view candidates' window) before the approval: where there is a display
  // and the demo runs on a terminal, unless --headless; --review asks for it anyway.
  bool review = false;
  bool headless = false;
  std::string review_keys;          // keys pressed once the window shows (scripts, tests)
  double review_exit_after = -1.0;  // s; < 0: until the operator closes it
  CommonFlags flags;                // --json (the report), --quiet, --progress
};

// Whether step 6 opens the review window, or approves rank 1 headless. Throws InputError for
// --review without a display.
bool review_in_window(const DemoArgs& a) {
  if (a.headless) return false;
  std::string why;
  const bool display = render::display_available(&why);
  if (a.review && !display) throw InputError("--review", "needs a window: " + why);
  return display && (a.review || (isatty(0) && isatty(1)));
}

// The operator reviews the candidates in a window and approves one (a, then y) through the gate;
// the rank approved, or none when the window was closed without.
std::optional<int> review_and_approve(const DemoArgs& a, const std::string& grasps_path, const std::string& view_path,
                                      const std::string& approval_path, const std::string& audit_log) {
  render::CandidateReview review(render::load_candidate_inputs(grasps_path));
  hardware::ApprovalRequest req;
  req.grasps_path = grasps_path;
  req.view_path = view_path;
  req.out_path = approval_path;
  req.overwrite = true;  // each run of the demo approves its own new plan
  const char* user = std::getenv("USER");
  req.operator_name = user && *user ? user : "gengrasp-demo operator";
  nlohmann::json record;
  review.set_approver(gate_approver(req, audit_log, &record));
  render::ViewerOptions vo;
  vo.title = "gengrasp demo: review and approve (a, then y)";
  render::Viewer viewer(vo);
  const render::Picture pic = review.picture();
  viewer.set_scene(pic.scene);
  viewer.set_camera(render::frame_picture(pic, 960, 720));
  viewer.set_legend(pic.legend);
  attach_review(viewer, review);
  viewer.grab();  // the first frame
  std::stringstream keys(a.review_keys);
  for (std::string k; std::getline(keys, k, ',');)
    if (!k.empty()) viewer.press_key({k});
  viewer.run(a.review_exit_after);
  return review.approved_rank();
}

// The test view with the best candidates drawn over it.
bool render_result(const HandModel& hand, const PointCloud& view, const PlanResult& plan, const std::string& path,
                   std::string* why) {
  if (!render::osmesa_available(why)) return false;
  render::Scene scene;
  scene.root.children.push_back(render::make_cloud_node(view));
  HandWorkspace ws = make_workspace(hand);
  for (size_t i = 0; i < std::min<size_t>(3, plan.candidates.size()); ++i) {
    const RankedGrasp& g = plan.candidates[i];
    forward_kinematics(hand, g.X_WH, g.q, ws);
    render::HandStyle style;
    style.opacity = i == 0 ? 1.0f : 0.35f;
    if (i == 0) style.color = render::Color{0.95f, 0.75f, 0.30f};
    render::Node n = render::make_hand_node(hand, ws, g.X_WH, style);
    n.name = "candidate" + std::to_string(i + 1);
    scene.root.children.push_back(std::move(n));
  }
  render::FitCameraParams fit;
  const render::CloudView nv = render::natural_view(view);
  fit.up = nv.up;
  fit.view_direction = nv.view_direction;
  render::Camera cam = render::fit_camera(render::scene_bounds(scene), fit);
  render::render_png(scene, cam, path);
  return true;
}

int run_demo(const DemoArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string assets = assets_dir();
  fs::create_directories(a.out);
  nlohmann::json report;
  std::ostream& info = info_stream(a.flags.talk());
  const Progress progress("demo", show_progress(a.flags.progress, a.flags.quiet));
  info << "gengrasp demo: the whole pipeline on the bundled defaults (outputs in " << a.out << ")\n";

  // 1. The bundled demonstrations (assets/demos/NAME/, taught from assets/demos/NAME.json), or
  //    taught afresh in simulation with --teach.
  std::vector<std::string> specs;
  for (const auto& e : fs::directory_iterator(fs::path(assets) / "demos"))
    if (e.path().extension() == ".json") specs.push_back(e.path().string());
  std::sort(specs.begin(), specs.end());
  if (specs.empty()) throw InputError(assets + "/demos", "holds no teaching spec");
  fs::path demos_dir = fs::path(assets) / "demos";
  if (a.teach) {
    demos_dir = fs::path(a.out) / "demos";
    fs::remove_all(demos_dir);
    info << "1. teaching " << specs.size() << " demonstrations in simulation\n";
    for (const auto& s : specs) {
      progress.say("teaching " + fs::path(s).stem().string());
      const hardware::TeachResult r = hardware::teach(s, (demos_dir / fs::path(s).stem()).string());
      info << "   " << r.demo.name << ": " << r.demo.views.size() << " views, " << r.touching_links
                << " links touching; trial " << (r.lift_success ? "lifted" : "did not lift") << "\n";
      report["demonstrations"].push_back({{"name", r.demo.name}, {"touching_links", r.touching_links},
                                          {"lift_success", r.lift_success}});
    }
  } else {
    info << "1. the " << specs.size() << " bundled demonstrations in " << demos_dir.string()
              << " (--teach teaches them afresh)\n";
  }

  // 2. Train A4.
  const std::vector<Demonstration> demos = load_demonstrations(demos_dir.string());
  if (!a.teach)
    for (const Demonstration& d : demos) {
      info << "   " << d.name << ": " << d.views.size() << " views of the " << d.object_name << "\n";
      report["demonstrations"].push_back({{"name", d.name}, {"folder", d.folder}, {"views", d.views.size()}});
    }
  HandLoadOptions ho;
  ho.load_visual_meshes = false;
  const HandModel hand = load_hand(demos.front().hand_urdf, ho);
  LearnParams lp;
  lp.variant = variant_preset("A4");
  lp.threads = a.threads;
  lp.seed = a.seed;
  const auto t_train = std::chrono::steady_clock::now();
  progress.say("training A4 on " + std::to_string(demos.size()) + " demonstrations");
  const GraspModel model = learn_grasp_model(hand, demos, lp, progress.callback("  "));
  const double train_s = seconds_since(t_train);
  const std::string model_path = (fs::path(a.out) / "model.ggm").string();
  save_grasp_model(model_path, model);
  info << "2. trained A4: " << model.contact_models.size() << " contact models -> " << model.prototypes.size()
            << " prototypes, " << model.grasp_views.size() << " grasp-view pairs (" << train_s << " s) -> "
            << model_path << "\n";
  report["model"] = {{"path", model_path}, {"contact_models", model.contact_models.size()},
                     {"prototypes", model.prototypes.size()}, {"grasp_views", model.grasp_views.size()},
                     {"train_s", train_s}};

  // 3. One view of a novel object.
  const std::string scene_path = a.test_scene.empty() ? (fs::path(assets) / "scenes/bottle_standing.json").string()
                                                      : a.test_scene;
  progress.say("seeing " + scene_path + " once with the simulated depth camera");
  const sim::Scene scene = sim::load_scene(scene_path);
  const sim::ObjectModel object = sim::build_object(scene.object);
  const sim::SettledObject settled = sim::settle_object(scene, object);
  const hardware::Capture cap = hardware::capture_view(scene, object, settled, 0);
  const std::string view_path = (fs::path(a.out) / "test_view.pcd").string();
  save_pcd(view_path, cap.cloud);
  info << "3. captured " << object.name << " (not taught) from one viewpoint -> " << view_path << "\n";
  report["view"] = {{"scene", scene_path}, {"object", object.name}, {"path", view_path}};

  // 4. Plan.
  PlanParams pp;
  pp.initial_grasps = a.initial_grasps;
  pp.annealing.steps = a.steps;
  pp.annealing.selection_steps = {1, std::max(2, a.steps / 10)};
  pp.threads = a.threads;
  pp.seed = a.seed;
  progress.say("planning (H1 " + std::to_string(pp.initial_grasps) + ", K " + std::to_string(pp.annealing.steps) + ")");
  PlanResult plan = plan_grasps(model, hand, cap.cloud, pp, progress.callback("  "));
  nlohmann::json checked;
  if (a.check.candidates > 0 && !plan.candidates.empty()) {
    sim::TrialParams tp;  // the protocol the grasp will be judged by, with the motion the planner checked
    tp.reach_style = motion::planned_reach_style(pp.experts.open_reach);
    progress.say("physics check: the best " + std::to_string(a.check.candidates) + " on a stand-in built from the view");
    checked = sim::check_and_rank(plan, hand, cap.cloud.viewpoint(), tp, a.check, pp.seed);
  }
  PlanSources src{fs::absolute(model_path).string(), file_hash(model_path), fs::absolute(hand.source_path()).string(),
                  file_hash(hand.source_path()), fs::absolute(view_path).string(), file_hash(view_path), cap.cloud.X_WC};
  const std::string grasps_path = (fs::path(a.out) / "grasps.json").string();
  nlohmann::json grasps = grasps_to_json(plan, model, hand, pp, src);
  if (!checked.is_null()) grasps["physics_check"] = checked;
  write_file_atomic(grasps_path, grasps.dump(2) + "\n");
  info << "4. planned (H1 " << pp.initial_grasps << ", K " << pp.annealing.steps << "): query densities "
            << plan.timing.query_densities << " s, generation " << plan.timing.generation << " s, optimisation "
            << plan.timing.optimisation << " s; " << plan.candidates.size() << " candidates -> " << grasps_path << "\n";
  if (!checked.is_null()) {
    info << "   physics check: " << checked["summary"].get<std::string>() << "\n";
  }
  report["plan"] = {{"candidates", plan.candidates.size()},
                    {"grasps", grasps_path},
                    {"timing_s", {{"query_densities", plan.timing.query_densities},
                                  {"generation", plan.timing.generation},
                                  {"optimisation", plan.timing.optimisation}}}};
  if (!checked.is_null()) report["plan"]["physics_check"] = checked;
  if (plan.candidates.empty()) throw InputError(scene_path, "the planner found no collision-free grasp");

  // 5. Draw it headless.
  const std::string png = (fs::path(a.out) / "candidates.png").string();
  std::string why;
  if (render_result(hand, cap.cloud, plan, png, &why)) {
    info << "5. drew the view and the best three candidates -> " << png << "\n";
    report["picture"] = png;
  } else {
    info << "5. no picture: " << why << "\n";
    report["picture"] = nullptr;
    report["no_picture"] = why;
  }

  // 6. Approve a grasp: the operator in the review window where there is one, else the best
  // grasp explicitly (operator gengrasp-demo); then try it in simulation through the gate.
  const std::string approval_path = (fs::path(a.out) / "approval.json").string();
  const hardware::AuditLog audit((fs::path(a.out) / "audit.jsonl").string());
  const bool window = review_in_window(a);
  std::optional<int> approved;
  if (window) {
    approved = review_and_approve(a, grasps_path, view_path, approval_path, audit.path());
    report["review"] = {{"window", true}, {"approved_rank", approved ? nlohmann::json(*approved) : nlohmann::json(nullptr)}};
  }
  try {
    if (window && !approved) throw std::runtime_error("not approved");
    if (!window) {
      hardware::ApprovalRequest req;
      req.grasps_path = grasps_path;
      req.rank = 1;
      req.view_path = view_path;
      req.out_path = approval_path;
      req.operator_name = "gengrasp-demo";
      req.overwrite = true;  // each run of the demo approves its own new plan
      hardware::approve_grasp(req, audit);
    }
    progress.say("trying the approved grasp in simulation through the gate");
    hardware::SimDriver driver(scene, object, settled);
    const nlohmann::json out = driver.execute(hardware::Gate(audit).check(approval_path, view_path, driver.name()));
    info << "6. simulated trial of " << (window ? "rank " + std::to_string(*approved) + ", approved in the review"
                                                 : std::string("the best grasp, approved by gengrasp-demo"))
         << " (-> " << approval_path << "): "
              << (out["lift_success"].get<bool>() ? "LIFTED" : "not lifted") << ", object rose "
              << out["object_rise_m"].get<double>() * 100 << " cm, robust "
              << (out["robust_success"].get<bool>() ? "yes" : "no") << "\n";
    report["trial"] = out;
  } catch (const hardware::GateRefusal& e) {
    info << "6. the approval gate refused the best grasp, nothing was tried: " << e.what() << "\n";
    report["trial"] = {{"refused", e.reason()}, {"message", e.what()}};
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()) != "not approved") throw;
    info << "6. no grasp was approved in the review: nothing was tried\n";
    report["trial"] = {{"not_approved", true}};
  }
  report["approval"] = approval_path;
  report["audit_log"] = audit.path();
  report["total_s"] = seconds_since(t0);
  const std::string report_path = (fs::path(a.out) / "report.json").string();
  write_file_atomic(report_path, report.dump(2) + "\n");
  if (a.flags.json) {
    nlohmann::json j = report;  // report.json, and where it is
    j["report"] = report_path;
    std::cout << j.dump(2) << "\n";
  }
  info << "done in " << seconds_since(t0) << " s; report -> " << report_path << "\n";
  return 0;
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  auto* cmd = app.add_subcommand("demo", "Run the whole pipeline on the bundled defaults (teach, train, plan, draw, try)");
  cmd->add_option("--out", a->out, "Folder for the demo's outputs")->capture_default_str();
  cmd->add_option("--scene", a->test_scene, "Test scene (default: the bundled standing bottle)");
  cmd->add_option("--initial-grasps", a->initial_grasps, "H^1 for the demo")->capture_default_str();
  cmd->add_option("--steps", a->steps, "Annealing steps K for the demo")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  cmd->add_option("--physics-check", a->check.candidates,
                  "Try the best K candidates on a stand-in built from the view and approve, of the first two that "
                  "held there, the one the pushes moved least (0: rank 1 by likelihood)")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_flag("--teach", a->teach, "Teach the bundled demonstrations afresh in simulation (into OUT/demos)");
  auto* review = cmd->add_flag("--review", a->review,
                               "Review and approve in a window (view candidates' keys) even when not on a terminal");
  cmd->add_flag("--headless", a->headless, "Never open the review window: approve the best grasp (as without a display)")
      ->excludes(review);
  cmd->add_option("--review-keys", a->review_keys, "Keys pressed in the review window once it shows (comma-separated)");
  cmd->add_option("--review-exit-after", a->review_exit_after, "Close the review window after this many seconds");
  add_common_flags(cmd, a->flags, "The demo's report (OUT/report.json: stage timings, paths, the trial)", true);
  add_package_path_flag(cmd);
  cmd->callback([a] { set_exit_code(run_demo(*a)); });
}

}  // namespace gengrasp::app
