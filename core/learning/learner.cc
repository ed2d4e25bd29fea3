#include "core/learning/learner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "core/cloud/cloud_io.h"
#include "core/cloud/view_description.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/parallel.h"
#include "core/common/random.h"
#include "core/common/stopwatch.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"

namespace gengrasp {

LearnParams::LearnParams() {
  prep.voxel_size = 0.003;
  // Demonstration views are of one object on a table; the plane goes.
  prep.remove_plane = true;
}

namespace {

// One feature per voxel of the registered cloud of all views (A1): the views
// overlap, and their union would count every surface several times.
SurfaceFeatures register_views(const std::vector<LearnedView>& views, double voxel) {
  SurfaceFeatures out;
  if (views.empty()) return out;
  out.descriptor = views[0].features.descriptor;
  std::unordered_set<std::uint64_t> occupied;
  const double cell = voxel > 0 ? voxel : 0.003;
  for (const auto& v : views) {
    for (size_t i = 0; i < v.features.size(); ++i) {
      const Eigen::Vector3d& p = v.features.points[i].p;
      const auto c = [&](double x) { return static_cast<std::uint64_t>(std::floor(x / cell) + (1 << 20)) & 0x1FFFFF; };
      const std::uint64_t key = (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
      if (!occupied.insert(key).second) continue;
      out.points.push_back(v.features.points[i]);
      if (!v.features.fpfh.empty()) out.fpfh.push_back(v.features.fpfh[i]);
    }
  }
  return out;
}

struct Candidate {
  ContactModel model;
  NormEntry entry;
};

}  // namespace

GraspModel learn_grasp_model_from_views(const HandModel& hand,
                                        const std::vector<Demonstration>& demos,
                                        const std::vector<std::vector<LearnedView>>& views,
                                        const LearnParams& params, const LearnProgress& progress,
                                        LearnReport* report) {
  auto say = [&](const std::string& s) { if (progress) progress(s); };
  Stopwatch whole;
  Stopwatch clock;
  GraspModel model;
  model.variant = params.variant;
  model.hand_urdf = hand.source_path();
  model.hand_hash = hand.source_path().empty() ? "" : file_hash(hand.source_path());
  for (const auto& l : hand.links()) model.link_names.push_back(l.name);
  model.dof_names = hand.dof_names();
  model.params = to_json(params);
  model.program_version = GENGRASP_VERSION;

  HandWorkspace ws = make_workspace(hand);
  std::vector<Candidate> candidates;
  std::vector<int> views_per_grasp;
  for (size_t g = 0; g < demos.size(); ++g) {
    const Demonstration& d = demos[g];
    const std::string where = d.folder.empty() ? d.name : d.folder + "/demonstration.json";
    model.demonstrations.push_back(
        {d.name, d.folder.empty() ? "" : where,
         d.folder.empty() ? "" : file_hash(where)});
    const Eigen::VectorXd h_g = joint_vector(hand, d.grasp().joints, where);
    const Eigen::VectorXd h_t = joint_vector(hand, d.approach().joints, where);
    clock.lap();
    model.hand_configs.emplace_back(h_g, h_t, params.hand_config);  // Eqs. 25-26
    model.timing.hand_configs += clock.lap();
    model.approach_offsets.push_back(d.grasp().X_WH.inverse() * d.approach().X_WH);
    forward_kinematics(hand, d.grasp().X_WH, h_g, ws);

    // View-based (A2-A6): one set of contact models per view; A1: one per grasp
    // on the registered cloud.
    std::vector<std::pair<int, SurfaceFeatures>> feature_sets;
    if (params.variant.view_based) {
      for (size_t m = 0; m < views[g].size(); ++m) feature_sets.emplace_back(static_cast<int>(m), views[g][m].features);
    } else {
      feature_sets.emplace_back(-1, register_views(views[g], params.prep.voxel_size));
    }
    views_per_grasp.push_back(static_cast<int>(feature_sets.size()));
    int made = 0;
    for (const auto& [m, features] : feature_sets) {
      for (int link : hand.contact_links()) {
        Candidate c;
        c.model = learn_contact_model(hand.surface(link), ws.X_WL[static_cast<size_t>(link)], features,
                                      params.contact);
        c.model.link = link, c.model.view = m, c.model.grasp = static_cast<int>(g);
        c.entry = {link, m, static_cast<int>(g), c.model.norm};
        made += c.model.norm > 0;
        candidates.push_back(std::move(c));
      }
    }
    model.timing.contact_models += clock.lap();
    say("grasp " + std::to_string(g + 1) + "/" + std::to_string(demos.size()) + " '" + d.name + "': " +
        std::to_string(feature_sets.size()) + " view(s), " + std::to_string(made) + " non-empty contact models");
  }

  // Eqs. 15-17.
  clock.lap();
  std::vector<NormEntry> entries;
  for (const auto& c : candidates) entries.push_back(c.entry);
  const SelectionResult sel = select_contact_models(
      entries, static_cast<int>(hand.contact_links().size()), views_per_grasp, params.selection);
  model.candidate_contact_models = 0;
  for (const auto& c : candidates) model.candidate_contact_models += c.model.norm > 0;
  for (size_t k = 0; k < candidates.size(); ++k) {
    const ContactModel& c = candidates[k].model;
    if (report) report->models.push_back({c.link, c.view, c.grasp, c.norm, static_cast<bool>(sel.kept[k])});
    if (sel.kept[k]) model.contact_models.push_back(std::move(candidates[k].model));
  }
  model.timing.selection = clock.lap();
  say("selection: kept " + std::to_string(model.contact_models.size()) + " of " +
      std::to_string(model.candidate_contact_models) + " contact models (eta " +
      std::to_string(params.selection.eta) + ", zeta " + std::to_string(params.selection.zeta) + ")");
  if (model.contact_models.empty())
    throw InputError(demos.empty() ? "demonstrations" : demos[0].folder,
                     "no contact model survived selection: do the demonstrated hand links touch the "
                     "object in the views?");

  // Alg. 1 lines 14-22.
  Rng rng(params.seed);
  ModelDistanceParams distance = params.distance;
  distance.threads = params.threads;
  ClusteringResult clusters = cluster_contact_models(model.contact_models, params.variant.merging, distance,
                                                     params.clustering, params.prototype, rng);
  model.timing.distances = clusters.distances_s;
  model.timing.clustering = clusters.clustering_s;
  model.timing.prototypes = clusters.prototypes_s;
  if (report) {
    report->distance_matrix = clusters.distances;
    report->ap = clusters.ap;
    report->damping = params.clustering.damping;
  }
  model.prototype_of = std::move(clusters.prototype_of);
  model.prototypes = std::move(clusters.prototypes);
  if (params.variant.merging)
    say("merging: " + std::to_string(model.contact_models.size()) + " contact models -> " +
        std::to_string(model.prototypes.size()) + " prototypes (affinity propagation, " +
        std::to_string(clusters.ap.iterations) + " iterations" + (clusters.ap.converged ? "" : ", NOT converged") + ")");

  // Grasp-view pairs (g, m) with their links' prototypes.
  std::map<std::pair<int, int>, GraspView> pairs;
  for (size_t k = 0; k < model.contact_models.size(); ++k) {
    const ContactModel& c = model.contact_models[k];
    GraspView& gv = pairs[{c.grasp, c.view}];
    gv.grasp = c.grasp, gv.view = c.view;
    gv.links.push_back(c.link);
    gv.prototypes.push_back(model.prototype_of[k]);
  }
  for (auto& [key, gv] : pairs) model.grasp_views.push_back(std::move(gv));
  model.timing.total = whole.lap();
  return model;
}

namespace {

// Loads, prepares and describes one demonstration view (Sec. 4); `threads` for the features.
LearnedView learn_view(const DemonstrationView& v, const LearnParams& params, int threads) {
  CloudLoadOptions opts;
  if (v.X_WC) opts.X_WC = *v.X_WC;
  const PointCloud cloud = load_cloud(v.cloud_path, opts);
  LearnedView lv;
  lv.camera = cloud.viewpoint();
  lv.features = describe_view(cloud, params.prep, params.features, params.variant.descriptor, params.seed, threads).features;
  return lv;
}

// Every view of every demonstration, the views shared out over params.threads
// workers (each view is independent and written to its own slot, so the result
// does not depend on the thread count). The first failing view's error, in
// view order, is rethrown.
std::vector<std::vector<LearnedView>> learn_views(const std::vector<Demonstration>& demos,
                                                  const LearnParams& params) {
  std::vector<std::pair<size_t, size_t>> jobs;  // (grasp, view)
  std::vector<std::vector<LearnedView>> views(demos.size());
  for (size_t g = 0; g < demos.size(); ++g) {
    views[g].resize(demos[g].views.size());
    for (size_t m = 0; m < demos[g].views.size(); ++m) jobs.emplace_back(g, m);
  }
  const int threads = parallel::worker_count(params.threads, jobs.size());
  // With one worker the features use all threads; with several, one each.
  const int feature_threads = threads == 1 ? params.threads : 1;
  std::vector<std::exception_ptr> errors(jobs.size());
  // Every job's error is kept, and the first by job order rethrown: the same message whatever the threads.
  parallel::for_each_index(jobs.size(), threads, [&](std::size_t k, std::size_t) {
    const auto [g, m] = jobs[k];
    try {
      views[g][m] = learn_view(demos[g].views[m], params, feature_threads);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return views;
}

}  // namespace

GraspModel learn_grasp_model(const HandModel& hand, const std::vector<Demonstration>& demos,
                             const LearnParams& params, const LearnProgress& progress, LearnReport* report) {
  Stopwatch clock;
  const std::string hash = hand.source_path().empty() ? "" : file_hash(hand.source_path());
  for (const Demonstration& d : demos)
    if (!d.hand_hash.empty() && !hash.empty() && d.hand_hash != hash)
      throw InputError(d.folder + "/demonstration.json",
                       "was taught with another hand (hash " + d.hand_hash + ") than " + hand.source_path() +
                           " (hash " + hash + ")");
  const std::vector<std::vector<LearnedView>> views = learn_views(demos, params);
  const double views_s = clock.lap();
  GraspModel model = learn_grasp_model_from_views(hand, demos, views, params, progress, report);
  model.timing.views = views_s;
  model.timing.total += views_s;
  return model;
}

}  // namespace gengrasp
