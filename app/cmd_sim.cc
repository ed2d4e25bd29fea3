// `gengrasp sim capture`: the simulated depth camera's view of a scene.
// `gengrasp sim trial`: a grasp tried in MuJoCo after simulation.md's protocol.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/param_args.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "hardware/camera/sim_capture.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"

namespace gengrasp::app {
namespace {

struct CaptureArgs {
  std::string scene;
  std::string out;
  int camera = 0;
  bool exact = false;
  bool json = false;
  bool quiet = false;
};

void run_capture(const CaptureArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const sim::Scene scene = sim::load_scene(a.scene);
  hardware::CaptureOptions options;
  options.noise.enabled = !a.exact;
  const hardware::Capture c = hardware::capture_scene(scene, a.camera, options);
  save_pcd(a.out, c.cloud);
  const double secs = seconds_since(t0);
  std::size_t finite = 0;
  for (const auto& p : c.cloud.points) finite += is_finite_point(p);
  const auto X_WO = pose_to_array(c.settled.X_WO);
  const auto X_WC = pose_to_array(c.cloud.X_WC);
  if (a.json) {
    nlohmann::json j = {{"scene", a.scene},
                        {"out", a.out},
                        {"camera", a.camera},
                        {"width", c.cloud.width},
                        {"height", c.cloud.height},
                        {"finite_points", finite},
                        {"X_WC", std::vector<double>(X_WC.begin(), X_WC.end())},
                        {"X_WO", std::vector<double>(X_WO.begin(), X_WO.end())},
                        {"settle_time_s", c.settled.time},
                        {"at_rest", c.settled.at_rest},
                        {"wall_s", secs}};
    std::cout << j.dump(2) << "\n";
  } else if (!a.quiet) {
    std::printf("wrote %s: %u x %u organised, %zu points (%.1f%% of pixels), camera %d\n", a.out.c_str(),
                c.cloud.width, c.cloud.height, finite, 100.0 * finite / c.cloud.size(), a.camera);
    std::printf("object %s settled in %.2f s%s at p (%.4f, %.4f, %.4f) q (%.4f, %.4f, %.4f, %.4f)\n",
                scene.object.name.c_str(), c.settled.time, c.settled.at_rest ? "" : " (still moving)",
                X_WO[0], X_WO[1], X_WO[2], X_WO[3], X_WO[4], X_WO[5], X_WO[6]);
  }
  if (!c.settled.at_rest)
    std::cerr << "gengrasp: warning: the object had not come to rest when the view was taken\n";
  set_exit_code(0);
}

struct TrialArgs {
  std::string scene;
  std::string grasps;
  int rank = 1;
  std::string hand;
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool no_pushes = false;
  bool json = false;
  bool quiet = false;  // accepted as by every command: the outcome is the result, printed either way
  std::string record;  // TRIAL.json to write (the trial at its named moments)
  double frame_period = 0.05;  // s between the frames recorded with it (0: moments only)
  std::string reach = "open";  // motion::ReachStyle by name
};

// `path` as seen from the folder of `from_file` (absolute when that fails).
std::string relative_to_file(const std::string& path, const std::string& from_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::absolute(path, ec);
  const fs::path base = fs::absolute(fs::path(from_file), ec).parent_path();
  const fs::path rel = fs::relative(target, base, ec);
  return ec || rel.empty() ? target.string() : rel.string();
}

// Writes the recorded trial as TRIAL.json (core/common/trial_record.h), with the full outcome.
void write_trial_record(const TrialArgs& a, const sim::TrialOutcome& o, const sim::Scene& scene,
                        const sim::ObjectModel& object, const HandModel& hand, const std::string& urdf,
                        const nlohmann::json& outcome) {
  const TrialRecord r = sim::make_trial_record(o, scene, object, hand, relative_to_file(urdf, a.record));
  nlohmann::json j = trial_record_to_json(r);
  j["outcome"] = outcome;
  const std::filesystem::path out(a.record);
  if (out.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(out.parent_path(), ec);
  }
  write_file_atomic(a.record, j.dump() + "\n");  // compact: the mesh makes it long
}

// The hand a grasp file was planned for: --hand, else GRASPS.json's "hand.urdf" (gengrasp plan
// records it), else the bundled hand.
std::string trial_hand(const TrialArgs& a) {
  if (!a.hand.empty()) return a.hand;
  const nlohmann::json j = read_json_file(a.grasps);
  if (j.is_object() && j.contains("hand") && j["hand"].is_object() && j["hand"].contains("urdf") &&
      j["hand"]["urdf"].is_string()) {
    const std::string urdf = j["hand"]["urdf"].get<std::string>();
    if (!std::filesystem::exists(urdf))
      throw InputError(a.grasps, "names hand " + urdf + ", which is not there (give --hand URDF)");
    return urdf;
  }
  return assets_dir() + "/hands/five_finger/five_finger.urdf";
}

void run_trial_command(const TrialArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const sim::Scene scene = sim::load_scene(a.scene);
  const std::string urdf = trial_hand(a);
  const HandModel hand = load_hand(urdf);
  // Everything is checked before anything is simulated.
  const motion::Grasp grasp = motion::load_grasp(a.grasps, hand, a.rank);
  const sim::ObjectModel object = sim::build_object(scene.object);
  sim::check_placement(scene, object);
  const sim::SettledObject settled = sim::settle_object(scene, object);
  sim::TrialParams params;
  params.reach_style = motion::parse_reach_style(a.reach, "--reach");
  params.pushes = !a.no_pushes;
  params.record_snapshots = !a.record.empty();
  params.frame_period = a.frame_period;  // frames for `view trial`'s player
  const std::uint64_t seed = a.seed_given ? a.seed : scene.seed;
  const sim::TrialOutcome o = sim::run_trial(scene, object, settled, hand, grasp, seed, params);
  const double secs = seconds_since(t0);
  nlohmann::json j = sim::outcome_json(o);
  j["scene"] = a.scene;
  j["grasps"] = a.grasps;
  j["rank"] = a.rank;
  j["hand"] = hand.name();
  j["seed"] = seed;
  j["wall_s"] = secs;
  if (!a.record.empty()) {
    write_trial_record(a, o, scene, object, hand, urdf, j);
    j["record"] = a.record;
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s rank %d on %s (hand %s, seed %llu)\n", a.grasps.c_str(), a.rank, a.scene.c_str(),
                hand.name().c_str(), static_cast<unsigned long long>(seed));
    std::printf("  lift %s (its centre of mass rose %.3f m%s), robust %s\n", o.lift_success ? "SUCCESS" : "failure",
                o.object_rise_m, o.tipped_over ? "; it tipped over" : "", !o.pushes_run ? "not tested (--no-pushes)" : o.robust_success ? "SUCCESS" : "failure");
    std::printf("  object moved %.4f m, turned %.2f deg in the palm; pushes %.4f m, %.2f deg\n",
                o.object_displacement_m, o.object_rotation_deg, o.push_displacement_m, o.push_rotation_deg);
    std::string links;
    for (const auto& l : o.links_in_contact) links += (links.empty() ? "" : ", ") + l;
    std::printf("  links in contact: %s\n", links.empty() ? "none" : links.c_str());
    std::printf("  initial penetration %.4f m, hand touched the table: %s, wrist error %.4f m\n",
                o.initial_penetration_m, o.hand_table_contact ? "yes" : "no", o.wrist_error_m);
    std::printf("  %.2f s simulated in %.2f s\n", o.simulated_time_s, secs);
    if (!a.record.empty())
      std::printf("  recorded %zu moments and %zu frames in %s\n", o.snapshots.size(), o.frames.size(), a.record.c_str());
  }
  for (const auto& w : o.warnings) std::cerr << "gengrasp: warning: " << w << "\n";
  set_exit_code(0);
}

}  // namespace

void register_sim_commands(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "simulated world: depth camera views and grasp trials (MuJoCo)");
  sim->require_subcommand(1);

  auto cap = std::make_shared<CaptureArgs>();
  CLI::App* c = sim->add_subcommand(
      "capture", "settle the scene's object on the table and write the depth camera's view as PCD "
                 "(world coordinates, table top at z = 0, camera pose in VIEWPOINT)");
  c->add_option("SCENE", cap->scene, "scene file (JSON, see hardware/sim/README.md)")->required();
  c->add_option("-o,--out", cap->out, "output .pcd")->required();
  c->add_option("--camera", cap->camera, "index of the scene's camera, from 0")->capture_default_str();
  c->add_flag("--exact", cap->exact, "no sensor noise (ground-truth depth)");
  add_json_flag(c, cap->json, "What was captured");
  add_quiet_flag(c, cap->quiet);
  c->callback([cap]() { run_capture(*cap); });

  auto trial = std::make_shared<TrialArgs>();
  CLI::App* t = sim->add_subcommand(
      "trial", "try a grasp in MuJoCo: reach, close, lift 20 cm, hold, six pushes of 10 x m N "
               "(simulation.md); prints lift and robust success");
  t->add_option("SCENE", trial->scene, "scene file (JSON)")->required();
  t->add_option("GRASPS", trial->grasps, "grasp file: one grasp or {\"grasps\": [...]} (hardware/motion/grasp.h)")
      ->required();
  t->add_option("--rank", trial->rank, "which grasp of the file, from 1")->capture_default_str();
  t->add_option("--hand", trial->hand, "hand URDF (default: the one GRASPS.json names, else the bundled five_finger hand)");
  t->add_option("--seed", trial->seed, "trial seed (default: the scene's)")
      ->each([trial](const std::string&) { trial->seed_given = true; });
  t->add_option("--reach", trial->reach,
                 "open: the fingers keep the pre-shape on the reach and shape at the grasp pose (as planned "
                 "with experts.open_reach); blended: they close while the wrist moves")
      ->capture_default_str();
  t->add_flag("--no-pushes", trial->no_pushes, "skip the six pushes (lift success only)");
  add_json_flag(t, trial->json, "The outcome");
  add_quiet_flag(t, trial->quiet);
  add_package_path_flag(t);
  t->add_option("--record", trial->record,
                "write TRIAL.json: the hand's links and the object at pregrasp, grasp, closed, lifted "
                "and pushed, with the object's mesh (for `gengrasp render trial`), and frames of the whole trial "
                "(--frame-period)");
  t->add_option("--frame-period", trial->frame_period,
                "with --record: also every link, the object and the contact forces this often, in simulated "
                "seconds, for `gengrasp view trial`'s player (0: the moments only)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  t->callback([trial]() { run_trial_command(*trial); });
}

}  // namespace gengrasp::app
