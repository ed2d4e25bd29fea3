// `gengrasp experiment`: the paper's study in simulation as one command (app/experiment/study.h),
// `gengrasp experiment merge` to combine shards, `gengrasp experiment report` to rewrite a report.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/experiment/study.h"
#include "app/experiment/study_report.h"
#include "app/param_args.h"
#include "app/progress.h"
#include "core/common/error.h"
#include "core/inference/grasp_io.h"

namespace gengrasp::app {
namespace fs = std::filesystem;
namespace {

struct ExperimentArgs {
  std::vector<std::string> testsets;
  std::string variants = "A1,A2,A3,A4,A5,A6";
  std::string train = "5,10";
  std::string at_variants = "A1,A4";
  std::string demos;
  std::string out;
  std::string shard;
  std::string records = "failures";
  std::string config;
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  int threads = 0;
  bool no_pictures = false;
  CommonFlags flags;  // --json, --quiet, --progress
  std::string at_from = "robust", at_posture = "closed";
  int physics_check = sim::PhysicsCheckParams{}.candidates;
  std::vector<std::string> check_sets;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void parse_shard(const std::string& s, StudyOptions& o) {
  if (s.empty()) return;
  const auto slash = s.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    o.shard = std::stoi(s.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    o.shards = std::stoi(s.substr(slash + 1), &used);
    if (used != s.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("--shard", "expected I/N (e.g. 0/4), got '" + s + "'");
  }
  if (o.shards < 1 || o.shards > 100000 || o.shard < 0 || o.shard >= o.shards)
    throw InputError("--shard", "'" + s + "': need 0 <= I < N <= 100000");
}

// What `experiment`, `experiment merge` and `experiment report` print with --json: the study
// folder, its report's files and each test set's Table 7 rows (as report.json holds them).
nlohmann::json summary_json(const nlohmann::json& report, const std::string& dir) {
  nlohmann::json j = {{"out", dir},
                      {"report_md", (fs::path(dir) / "report.md").string()},
                      {"report_json", (fs::path(dir) / "report.json").string()},
                      {"conditions", report.value("conditions", nlohmann::json::array())},
                      {"testsets", nlohmann::json::object()}};
  if (report.contains("testsets"))
    for (const auto& [set, t] : report["testsets"].items())
      if (t.contains("table7")) j["testsets"][set] = {{"table7", t["table7"]}};
  return j;
}

int run_experiment(const ExperimentArgs& a) {
  StudyOptions o;
  o.testsets = a.testsets;
  o.variants = split_list(a.variants);
  o.regimes = split_list(a.train);
  o.at_variants = split_list(a.at_variants);
  if (o.variants.empty()) throw InputError("--variants", "names no variant");
  if (o.regimes.empty()) throw InputError("--train", "names no training regime");
  o.demos_dir = a.demos.empty() ? assets_dir() + "/demos" : a.demos;
  o.out = a.out;
  o.seed = a.seed;
  o.threads = a.threads;
  parse_shard(a.shard, o);
  if (a.records == "none") o.records = TrialRecords::kNone;
  else if (a.records == "failures") o.records = TrialRecords::kFailures;
  else if (a.records == "all") o.records = TrialRecords::kAll;
  else throw InputError("--records", "must be none, failures or all, not '" + a.records + "'");
  o.pictures = !a.no_pictures;
  o.progress = show_progress(a.flags.progress, a.flags.quiet);
  if (a.at_posture != "closed" && a.at_posture != "planned")
    throw InputError("--at-posture", "must be closed or planned");
  o.self_closed_posture = a.at_posture == "closed";
  if (a.at_from != "robust" && a.at_from != "lift") throw InputError("--at-from", "must be robust or lift");
  o.self_requires_robust = a.at_from == "robust";
  o.check.candidates = a.physics_check;
  for (const std::string& s : a.check_sets) apply_field_assignment(sim::physics_check_fields(o.check), s, "--check-set");
  if (!a.config.empty()) apply_plan_json(read_json_file(a.config), o.plan, a.config);
  for (const auto& s : a.sets) apply_plan_json(assignment_to_json(s), o.plan, "--set " + s);
  const int n = run_study(o);
  if (a.flags.json) {
    // A shard writes no report (`experiment merge` does).
    nlohmann::json j = {{"out", a.out}, {"shard", nullptr}};
    if (o.shards > 1)
      j["shard"] = std::to_string(o.shard) + "/" + std::to_string(o.shards);
    else
      j = summary_json(read_json_file(a.out + "/report.json"), a.out);
    j["trials"] = n;
    std::cout << j.dump(2) << "\n";
  } else if (a.flags.talk()) {
    std::cout << "experiment: " << n << " trials in " << a.out;
    if (o.shards > 1)
      std::cout << " (shard " << o.shard << "/" << o.shards << "; combine with `gengrasp experiment merge`)\n";
    else
      std::cout << "; report in " << a.out << "/report.md and report.json\n";
  }
  return 0;
}

void print_summary(const nlohmann::json& report, const std::string& dir, const CommonFlags& flags) {
  if (flags.json) {
    std::cout << summary_json(report, dir).dump(2) << "\n";
    return;
  }
  if (!flags.talk()) return;
  for (const auto& [set, t] : report["testsets"].items()) {
    if (!t.contains("table7")) continue;
    std::cout << set << ":\n";
    for (const auto& r : t["table7"])
      std::cout << "  " << r["condition"].get<std::string>() << ": lift " << r["lift"] << "/" << r["trials"]
                << ", robust " << r["robust"] << "/" << r["trials"] << "\n";
  }
  std::cout << "report in " << dir << "/report.md and report.json\n";
}

}  // namespace

void register_experiment_command(CLI::App& app) {
  auto a = std::make_shared<ExperimentArgs>();
  auto* cmd = app.add_subcommand(
      "experiment",
      "The paper's study in simulation: train every variant, plan on every test case seen once, execute the best "
      "grasp in MuJoCo, report success, McNemar tests, failures and timings");
  cmd->add_option("--testset", a->testsets, "Test set (assets/testsets/*.json); repeatable")->check(CLI::ExistingFile);
  cmd->add_option("--variants", a->variants, "Variants, comma-separated (A1..A6)")->capture_default_str();
  cmd->add_option("--train", a->train, "Training regimes: 5, 10 (demonstrations) and AT (autonomous training)")
      ->capture_default_str();
  cmd->add_option("--at-variants", a->at_variants, "The variants autonomous training is run for")->capture_default_str();
  cmd->add_option("--demos", a->demos, "Folder of the ten demonstrations (default: the bundled assets/demos)");
  cmd->add_option("-o,--output", a->out, "Study folder (trials, models, report)");
  cmd->add_option("--shard", a->shard, "Run the trials numbered I mod N only (I/N, I from 0)");
  cmd->add_option("--records", a->records, "Which trials keep a drawable TRIAL.json: none, failures or all")
      ->capture_default_str();
  cmd->add_flag("--no-pictures", a->no_pictures, "No failure.png per failed trial");
  cmd->add_option("--config", a->config, "Planner parameters (JSON, as GRASPS.json's params)");
  cmd->add_option("--set", a->sets, "Override a planner parameter, e.g. --set initial_grasps=5000");
  cmd->add_option("--seed", a->seed, "Random seed of the study")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores); results do not depend on it")
      ->capture_default_str();
  add_progress_flag(cmd, a->flags.progress);
  cmd->add_option("--at-from", a->at_from,
                  "Which 10-grasp trials AT learns from: robust (held through the pushes) or lift (the paper's)")
      ->capture_default_str();
  cmd->add_option("--at-posture", a->at_posture,
                  "The posture AT's self-taught demonstrations record: closed (where the fingers stopped in the "
                  "trial, as teaching records) or planned (the planned grasp)")
      ->capture_default_str();
  cmd->add_option("--physics-check", a->physics_check,
                  "Try the best K candidates on a stand-in built from the view and execute, of the first two that "
                  "hold there, the one the pushes move least (hardware/sim/trial/physics_check.h; 0: rank 1)")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_option("--check-set", a->check_sets,
                  "Override a physics-check parameter, e.g. --check-set proxy.density=300 (repeatable)");
  add_json_flag(cmd, a->flags.json, "The study folder, its report's files and each test set's Table 7");
  add_quiet_flag(cmd, a->flags.quiet);
  add_package_path_flag(cmd);

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  auto* merge = cmd->add_subcommand("merge", "Combine shard folders into one study folder and write its report");
  merge->add_option("SHARD_DIR", *dirs, "Study folders of the shards")->required()->check(CLI::ExistingDirectory);
  merge->add_option("-o,--output", *merged, "The combined study folder")->required();
  auto merge_flags = std::make_shared<CommonFlags>();
  add_common_flags(merge, *merge_flags, "The combined folder, its report's files and each test set's Table 7", false);
  merge->callback([dirs, merged, merge_flags] {
    print_summary(merge_study(*dirs, *merged), *merged, *merge_flags);
    set_exit_code(0);
  });
  auto rdir = std::make_shared<std::string>();
  auto* report = cmd->add_subcommand("report", "Write a study folder's report again from its trials");
  report->add_option("DIR", *rdir, "Study folder")->required()->check(CLI::ExistingDirectory);
  auto report_flags = std::make_shared<CommonFlags>();
  add_common_flags(report, *report_flags, "The folder, its report's files and each test set's Table 7", false);
  report->callback([rdir, report_flags] {
    print_summary(write_study_report(*rdir), *rdir, *report_flags);
    set_exit_code(0);
  });

  cmd->callback([a, cmd, merge, report] {
    if (merge->parsed() || report->parsed()) return;
    if (a->testsets.empty()) throw InputError("experiment", "--testset is required");
    if (a->out.empty()) throw InputError("experiment", "-o DIR is required");
    set_exit_code(run_experiment(*a));
  });
}

}  // namespace gengrasp::app
