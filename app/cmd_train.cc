// `gengrasp train` (learn a grasp model from demonstrations) and `gengrasp model info`.
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/common/stopwatch.h"
#include "core/learning/cluster_report.h"
#include "app/common_flags.h"
#include "app/param_args.h"
#include "app/progress.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/learning/learner.h"
#include "core/learning/model_io.h"

namespace gengrasp::app {
namespace {

struct TrainArgs {
  std::vector<std::string> demos;
  std::string output, report;
  std::string variant = "A4";
  std::string config;
  std::vector<std::string> sets;
  std::string hand;
  int threads = 0;
  std::uint64_t seed = 1;
  CommonFlags flags;  // --json, --quiet, --progress
};

int run_train(const TrainArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  LearnParams params;
  params.variant = variant_preset(a.variant);
  if (!a.config.empty()) apply_json(read_json_file(a.config), params, a.config);
  for (const auto& s : a.sets) apply_json(assignment_to_json(s), params, "--set " + s);
  params.threads = a.threads;
  params.seed = a.seed;

  // Each argument is a demonstration folder or a folder of them.
  std::vector<Demonstration> demos;
  std::string sources;
  for (const std::string& path : a.demos) {
    if (std::filesystem::exists(std::filesystem::path(path) / "demonstration.json")) {
      demos.push_back(load_demonstration(path));
    } else {
      for (Demonstration& d : load_demonstrations(path)) demos.push_back(std::move(d));
    }
    sources += (sources.empty() ? "" : ", ") + path;
  }
  const std::string urdf = a.hand.empty() ? demos.front().hand_urdf : a.hand;
  HandLoadOptions ho;
  ho.wrist_link = demos.front().wrist_link;
  ho.load_visual_meshes = false;
  const HandModel hand = load_hand(urdf, ho);
  std::ostream& info = info_stream(a.flags.talk());
  const Progress progress("train", show_progress(a.flags.progress, a.flags.quiet));
  info << "training " << describe(params.variant) << " on " << demos.size() << " demonstration(s) from "
              << sources << " with hand '" << hand.name() << "' (" << hand.num_dof() << " dof)\n";
  LearnReport report;
  progress.say(describe(params.variant) + " on " + std::to_string(demos.size()) + " demonstration(s)");
  const GraspModel model = learn_grasp_model(hand, demos, params, progress.callback(), &report);
  save_grasp_model(a.output, model);
  if (!a.report.empty()) {
    nlohmann::json r = learn_report_json(report, model);
    r["output"] = a.output;
    r["variant"] = describe(params.variant);
    write_file_atomic(a.report, r.dump(1) + "\n");
  }
  const double seconds = seconds_since(t0);
  if (a.flags.json) {
    nlohmann::json j = model_metadata(model);
    j["output"] = a.output;
    j["time_s"] = seconds;
    j["stage_time_s"] = learn_timing_json(model.timing);
    std::cout << j.dump(2) << "\n";
  } else if (a.flags.talk()) {
    std::cout << "wrote " << a.output << ": " << model.contact_models.size() << " contact models, "
              << model.prototypes.size() << " prototypes, " << model.grasp_views.size()
              << " grasp-view pairs (" << seconds << " s)\n";
    const LearnTiming& t = model.timing;
    std::cout << "  time by stage: views " << t.views << " s, contact models " << t.contact_models
              << " s, hand configurations " << t.hand_configs << " s, selection " << t.selection
              << " s, distances " << t.distances << " s, affinity propagation " << t.clustering
              << " s, prototypes " << t.prototypes << " s\n";
  }
  return 0;
}

// Each cluster with its members and their distances to the exemplar (core/learning/cluster_report.h).
nlohmann::json clusters_json(const std::vector<ClusterSummary>& clusters) {
  nlohmann::json out = nlohmann::json::array();
  for (const ClusterSummary& c : clusters) {
    nlohmann::json members = nlohmann::json::array();
    for (const ClusterMember& k : c.members)
      members.push_back({{"model", k.model}, {"demonstration", k.demonstration}, {"grasp", k.grasp}, {"view", k.view},
                         {"link", k.link}, {"weight", k.weight}, {"distance", k.distance}, {"exemplar", k.exemplar},
                         {"outlier", k.outlier}});
    out.push_back({{"prototype", c.prototype}, {"link", c.link}, {"links", c.links},
                   {"demonstrations", c.demonstrations}, {"farthest", c.farthest}, {"outliers", c.outliers},
                   {"members", members}});
  }
  return out;
}

void print_clusters(const std::vector<ClusterSummary>& clusters, std::size_t n_models) {
  int outliers = 0;
  for (const ClusterSummary& c : clusters) outliers += c.outliers;
  std::cout << "  clusters: " << clusters.size() << " prototypes of " << n_models << " contact models, " << outliers
            << " outlier member(s)\n"
            << "  (distance to the exemplar, Eq. 22 over its cap, from the weights of Eq. 24: 0 the exemplar, "
               "1 the distance cap; outlier at half of it or more)\n";
  char line[256];
  for (const ClusterSummary& c : clusters) {
    std::snprintf(line, sizeof line, "  C%-3d %-16s %3zu member(s), %d link(s), %d demonstration(s), farthest %.2f%s\n",
                  c.prototype, c.link.c_str(), c.members.size(), c.links, c.demonstrations, c.farthest,
                  c.outliers ? (", " + std::to_string(c.outliers) + " outlier(s)").c_str() : "");
    std::cout << line;
    for (const ClusterMember& k : c.members) {
      std::snprintf(line, sizeof line, "        %-14s g%-2d v%-2d %-16s %.2f%s\n",
                    k.demonstration.empty() ? "?" : k.demonstration.c_str(), k.grasp, k.view, k.link.c_str(), k.distance,
                    k.exemplar ? "  exemplar" : k.outlier ? "  OUTLIER" : "");
      std::cout << line;
    }
  }
}

// The report is the result: --quiet changes nothing here.
int run_model_info(const std::string& path, bool json, bool clusters) {
  const GraspModel m = load_grasp_model(path);
  nlohmann::json j = model_metadata(m);
  const std::vector<ClusterSummary> report = clusters ? cluster_report(m) : std::vector<ClusterSummary>{};
  if (json) {
    if (clusters) j["clusters"] = clusters_json(report);
    nlohmann::json links = nlohmann::json::array();
    for (const auto& gv : m.grasp_views) {
      nlohmann::json l = nlohmann::json::array();
      for (size_t k = 0; k < gv.links.size(); ++k)
        l.push_back({{"link", m.link_names[static_cast<size_t>(gv.links[k])]}, {"prototype", gv.prototypes[k]}});
      links.push_back({{"grasp", gv.grasp}, {"view", gv.view}, {"links", l}});
    }
    j["grasp_views"] = links;
    nlohmann::json protos = nlohmann::json::array();
    for (const auto& p : m.prototypes)
      protos.push_back({{"exemplar", p.exemplar}, {"members", p.members}, {"kernels", p.density.size()},
                        {"link", m.link_names[static_cast<size_t>(m.contact_models[static_cast<size_t>(p.exemplar)].link)]}});
    j["prototypes"] = protos;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << path << ": gengrasp model, format " << kModelFormatVersion << ", variant " << describe(m.variant)
            << ", program " << m.program_version << "\n"
            << "  hand: " << m.hand_urdf << " (" << m.dof_names.size() << " dof, hash " << m.hand_hash << ")\n"
            << "  demonstrations: " << m.demonstrations.size() << "\n"
            << "  contact models: " << m.contact_models.size() << " kept of " << m.candidate_contact_models << "\n"
            << "  prototypes: " << m.prototypes.size() << "\n"
            << "  grasp-view pairs: " << m.grasp_views.size() << "\n";
  for (const auto& d : m.demonstrations) std::cout << "    " << d.name << "  " << d.hash << "\n";
  if (clusters) print_clusters(report, m.contact_models.size());
  return 0;
}

}  // namespace

void register_learning_commands(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* train = app.add_subcommand("train", "Learn a grasp model from demonstrations (Kopicki 2019, Sec. 5)");
  train->add_option("DEMOS", a->demos, "Demonstration folders, or folders whose sub-folders hold them")->required();
  train->add_option("--report", a->report, "Write what training did (models, distances, clusters; JSON)");
  train->add_option("-o,--output", a->output, "Model file to write")->required();
  train->add_option("--variant", a->variant, "A1..A6 (the paper's Table 6)")->capture_default_str();
  train->add_option("--config", a->config, "JSON file of learning parameters (see README)");
  train->add_option("--set", a->sets, "Override one parameter, e.g. --set selection.eta=0.3 (repeatable)");
  train->add_option("--hand", a->hand, "Hand URDF (default: the one the demonstrations name)");
  train->add_option("--threads", a->threads, "Worker threads (0: all cores)")->capture_default_str();
  train->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  add_common_flags(train, a->flags, "The model's metadata", true);
  add_package_path_flag(train);
  train->callback([a] { set_exit_code(run_train(*a)); });

  auto* model = app.add_subcommand("model", "Inspect grasp model files");
  model->require_subcommand(1);
  auto path = std::make_shared<std::string>();
  auto flags = std::make_shared<CommonFlags>();
  auto clusters = std::make_shared<bool>(false);
  auto* info = model->add_subcommand("info", "Variant, parameters, demonstrations, contact models, prototypes");
  info->add_option("MODEL", *path, "Model file")->required();
  info->add_flag("--clusters", *clusters,
                 "Each cluster's members (demonstration, view, link) and their distances to the exemplar, outliers flagged");
  add_common_flags(info, *flags, "The model's variant, parameters, demonstrations and prototypes", false);
  info->callback([path, flags, clusters] { set_exit_code(run_model_info(*path, flags->json, *clusters)); });
}

}  // namespace gengrasp::app
