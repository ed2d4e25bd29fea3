#include "app/experiment/study.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/experiment/study_report.h"
#include "app/progress.h"
#include "core/cloud/cloud_io.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_input.h"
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
#include "hardware/sim/trial/settle.h"
#include "render/builders/trial_builder.h"
#include "render/osmesa/osmesa_renderer.h"

namespace gengrasp::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {


// The cases' plan-seed mix: FNV-1a's step with an offset basis that lacks the standard one's
// last digit (14695981039346656037, content_hash in core/common/atomic_file.h). Kept as it is:
// every seed, and so every result the README reports, derives from it.
std::uint64_t fnv64(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

struct Job {
  std::string regime, variant;
  int set = 0, c = 0;
  long index = 0;  // position in the canonical order (regime, variant, test set, case)
};

// One test case's world, settled and seen once; shared by every trial on it.
struct CaseWorld {
  sim::ObjectModel object;
  sim::SettledObject settled;
  PointCloud view;
  std::string view_path;
};

// A trained model and what training did (for the report's Fig. 14 and Table 9).
struct TrainedModel {
  std::unique_ptr<GraspModel> model;
  json summary;
};

class Study {
 public:
  explicit Study(const StudyOptions& o) : o_(o) {
    for (const std::string& v : o.variants) variant_preset(v);  // unknown names fail now
    for (const std::string& r : o.regimes)
      if (r != "5" && r != "10" && r != "AT") throw InputError("--train", "'" + r + "' is not 5, 10 or AT");
    for (const std::string& t : o.testsets) sets_.push_back(sim::load_testset(t));
    for (const std::string& n : o.first_five) five_.push_back(demo_folder(n));
    ten_ = five_;
    const bool needs_ten = std::any_of(o.regimes.begin(), o.regimes.end(), [](auto& r) { return r != "5"; });
    if (needs_ten)
      for (const std::string& n : o.next_five) ten_.push_back(demo_folder(n));
    const Demonstration first = load_demonstration(five_.front());
    hand_ = std::make_unique<HandModel>(load_hand(first.hand_urdf));
    make_jobs();
  }

  int run() {
    fs::create_directories(o_.out);
    std::vector<const Job*> mine;
    for (const Job& j : jobs_)
      if (j.index % o_.shards == o_.shard) mine.push_back(&j);
    // Grouped by case (one settling and one view each); AT after the rest, since it learns
    // from the 10-grasp trials.
    std::stable_sort(mine.begin(), mine.end(), [](const Job* a, const Job* b) {
      const bool at_a = a->regime == "AT", at_b = b->regime == "AT";
      if (at_a != at_b) return at_b;
      return std::tie(a->set, a->c) < std::tie(b->set, b->c);
    });
    const Progress progress("experiment", o_.progress);
    int done = 0, lifted = 0;
    std::pair<int, int> current{-1, -1};
    std::unique_ptr<CaseWorld> world;
    for (const Job* j : mine) {
      if (current != std::make_pair(j->set, j->c)) {
        world.reset();
        current = {j->set, j->c};
      }
      const json r = run_or_reuse(*j, world);
      ++done;
      lifted += r.value("lift_success", false);
      print_progress(progress, *j, r, done, static_cast<int>(mine.size()), lifted);
    }
    if (o_.shards == 1) write_study_report(o_.out);
    return done;
  }

 private:
  std::string demo_folder(const std::string& name) const {
    const fs::path p = fs::path(o_.demos_dir) / name;
    if (!fs::is_regular_file(p / "demonstration.json"))
      throw InputError(p.string(), "demonstration not found (the study's training set is assets/demos/NAME/)");
    return p.string();
  }

  void make_jobs() {
    long index = 0;
    for (const std::string& r : o_.regimes)
      for (const std::string& v : o_.variants) {
        if (r == "AT" && std::find(o_.at_variants.begin(), o_.at_variants.end(), v) == o_.at_variants.end()) continue;
        for (int s = 0; s < static_cast<int>(sets_.size()); ++s)
          for (int c = 0; c < static_cast<int>(sets_[static_cast<size_t>(s)].cases.size()); ++c)
            jobs_.push_back({r, v, s, c, index++});
      }
  }

  const sim::TestCase& test_case(const Job& j) const {
    return sets_[static_cast<size_t>(j.set)].cases[static_cast<size_t>(j.c)];
  }
  std::string case_id(const Job& j) const { return sets_[static_cast<size_t>(j.set)].name + "/" + test_case(j).name; }
  fs::path trial_dir(const Job& j) const {
    return fs::path(o_.out) / "trials" / j.regime / j.variant / sets_[static_cast<size_t>(j.set)].name /
           test_case(j).name;
  }
  std::uint64_t plan_seed(const Job& j) const { return o_.seed ^ fnv64(case_id(j)); }

  CaseWorld& world_of(const Job& j, std::unique_ptr<CaseWorld>& world) {
    if (world) return *world;
    const sim::TestCase& tc = test_case(j);
    world = std::make_unique<CaseWorld>();
    world->object = sim::build_object(tc.scene.object);
    world->settled = sim::settle_object(tc.scene, world->object);
    hardware::Capture cap = hardware::capture_view(tc.scene, world->object, world->settled, 0);
    world->view = std::move(cap.cloud);
    const fs::path vp = fs::path(o_.out) / "views" / sets_[static_cast<size_t>(j.set)].name / (tc.name + ".pcd");
    fs::create_directories(vp.parent_path());
    PcdWriteOptions compressed;
    compressed.encoding = PcdEncoding::kBinaryCompressed;
    save_pcd(vp.string(), world->view, compressed);
    world->view_path = fs::absolute(vp).string();
    return *world;
  }

  // The demonstrations a job's model learns from.
  std::vector<std::string> training_folders(const Job& j) const {
    if (j.regime == "5") return five_;
    std::vector<std::string> f = ten_;
    if (j.regime == "AT") {
      const std::string object = test_case(j).scene.object.name;
      const fs::path self = fs::path(o_.out) / "self" / j.variant;
      std::vector<std::string> extra;
      if (fs::is_directory(self))
        for (const auto& e : fs::directory_iterator(self))
          if (fs::is_regular_file(e.path() / "demonstration.json") &&
              load_demonstration(e.path().string()).object_name != object)  // leave this object out
            extra.push_back(e.path().string());
      std::sort(extra.begin(), extra.end());
      f.insert(f.end(), extra.begin(), extra.end());
    }
    return f;
  }

  std::string model_key(const Job& j, const std::vector<std::string>& folders) const {
    // AT keys its own model even when no other object lifted (then it learns from the ten alone):
    // the report's training table has a row for every condition.
    std::string k = j.variant + (j.regime == "AT" ? "|AT|" : "|") + to_json(o_.learn).dump();
    for (const std::string& f : folders) k += "|" + file_hash((fs::path(f) / "demonstration.json").string());
    return content_hash(k);
  }

  TrainedModel& model_for(const Job& j) {
    const std::vector<std::string> folders = training_folders(j);
    const std::string key = model_key(j, folders);
    auto it = models_.find(key);
    if (it != models_.end()) return it->second;
    const fs::path dir = fs::path(o_.out) / "models";
    const std::string stem = j.regime == "AT" ? "AT_" + j.variant + "_" + key : j.regime + "_" + j.variant;
    const fs::path file = dir / (stem + ".ggm"), info = dir / (stem + ".json");
    TrainedModel t;
    if (fs::exists(file) && fs::exists(info)) {
      json s = read_json_file(info.string());
      if (s.value("key", "") == key) {
        t.model = std::make_unique<GraspModel>(load_grasp_model(file.string()));
        t.summary = s;
      }
    }
    if (!t.model) {
      if (j.regime == "AT") check_ten_complete(j);
      std::vector<Demonstration> demos;
      for (const std::string& f : folders) demos.push_back(load_demonstration(f));
      LearnParams lp = o_.learn;
      lp.variant = variant_preset(j.variant);
      lp.threads = o_.threads;
      LearnReport report;
      const Stopwatch clock;
      t.model = std::make_unique<GraspModel>(learn_grasp_model(*hand_, demos, lp, {}, &report));
      const double secs = clock.seconds();
      fs::create_directories(dir);
      save_grasp_model(file.string(), *t.model);
      int kept = 0;
      for (const auto& m : report.models) kept += m.kept;
      t.summary = {{"key", key},
                   {"regime", j.regime},
                   {"variant", j.variant},
                   {"file", fs::relative(file, o_.out).string()},
                   {"demonstrations", folders.size()},
                   {"grasp_views", t.model->grasp_views.size()},
                   {"contact_models_candidate", t.model->candidate_contact_models},
                   {"contact_models_nonempty", report.models.size()},
                   {"contact_models_kept", kept},
                   {"prototypes", t.model->prototypes.size()},
                   {"train_s", secs}};
      write_file_atomic(info.string(), t.summary.dump(1) + "\n");
    }
    return models_.emplace(key, std::move(t)).first->second;
  }

  // AT in a shard learns from every case's 10-grasp trial; they must all be there.
  void check_ten_complete(const Job& j) const {
    for (const Job& k : jobs_)
      if (k.regime == "AT" && k.variant == j.variant) {
        Job ten = k;
        ten.regime = "10";
        if (!fs::exists(trial_dir(ten) / "result.json"))
          throw InputError(trial_dir(ten).string(),
                           "missing: AT learns from every case's 10-grasp trial; run --train 10 (all shards), "
                           "merge them into " + o_.out + ", then run AT there");
      }
  }

  std::string trial_key(const Job& j, const TrainedModel& m) const {
    const sim::TestCase& tc = test_case(j);
    json k = {{"case", case_id(j)}, {"object", tc.scene.object.name}, {"model", m.summary.value("key", "")},
              {"plan", plan_params_json(o_.plan)}, {"seed", o_.seed}, {"scene_seed", tc.scene.seed},
              {"push_force_per_kg", o_.trial.push_force_per_kg}, {"pushes", o_.trial.pushes},
              {"reach_style", motion::reach_style_name(o_.trial.reach_style)},
              {"testset", file_hash(sets_[static_cast<size_t>(j.set)].path)}};
    // What a 10-grasp trial saves for AT (kept out of the key when off, so older runs resume).
    if (j.regime == "10" && o_.self_closed_posture) k["self_closed_posture"] = true;  // since 2026-12-20
    if (j.regime == "10" && !o_.self_requires_robust) k["self_from_lift"] = true;
    if (o_.check.candidates > 0) {
      sim::PhysicsCheckParams check = o_.check;
      k["physics_check"] = fields_to_json(sim::physics_check_fields(check));
    }
    return content_hash(k.dump());
  }

  json run_or_reuse(const Job& j, std::unique_ptr<CaseWorld>& world) {
    TrainedModel& m = model_for(j);
    const std::string key = trial_key(j, m);
    const fs::path dir = trial_dir(j);
    const fs::path result = dir / "result.json";
    if (fs::exists(result)) {
      try {
        json r = read_json_file(result.string());
        if (r.value("key", "") == key) return r;
      } catch (const std::exception&) {
        // damaged or partial: run it again
      }
    }
    json r = run_trial_job(j, m, world_of(j, world));
    r["key"] = key;
    fs::create_directories(dir);
    write_file_atomic(result.string(), r.dump(1) + "\n");
    return r;
  }

  json run_trial_job(const Job& j, TrainedModel& m, const CaseWorld& w) {
    const sim::TestCase& tc = test_case(j);
    const fs::path dir = trial_dir(j);
    fs::create_directories(dir);
    json r = {{"format", "gengrasp-study-trial"}, {"version", 1}, {"regime", j.regime}, {"variant", j.variant},
              {"testset", sets_[static_cast<size_t>(j.set)].name}, {"case", tc.name},
              {"object", tc.scene.object.name}, {"thick", tc.thick}, {"index", j.index},
              {"model", m.summary}, {"view", fs::relative(w.view_path, o_.out).string()},
              {"settled", {{"at_rest", w.settled.at_rest}}}};
    PlanParams pp = o_.plan;
    pp.seed = plan_seed(j);
    pp.threads = o_.threads;
    const Stopwatch clock;
    PlanResult plan;
    try {
      plan = plan_grasps(*m.model, *hand_, w.view, pp);
    } catch (const InputError& e) {
      r["plan_error"] = e.what();
    }
    const double plan_s = clock.seconds();
    r["timing"] = {{"plan_s", plan_s},
                   {"query_densities_s", plan.timing.query_densities},
                   {"generation_s", plan.timing.generation},
                   {"optimisation_s", plan.timing.optimisation},
                   {"selection_s", plan.timing.selection}};
    r["candidates"] = plan.candidates.size();
    if (plan.candidates.empty()) {
      r["lift_success"] = false;
      r["robust_success"] = false;
      r["failure"] = "not planned";
      return r;
    }
    int chosen = 0;
    if (o_.check.candidates > 0) {
      const sim::PhysicsCheck c = sim::physics_check(plan, *hand_, w.view.viewpoint(), o_.trial, o_.check, tc.scene.seed);
      chosen = c.chosen;
      r["physics_check"] = sim::physics_check_json(c, o_.check);  // as GRASPS.json records it
      r["timing"]["physics_check_s"] = c.seconds;
    }
    const RankedGrasp& g = plan.candidates[static_cast<std::size_t>(chosen)];
    r["rank1"] = rank1_json(g, *m.model);
    r["rank1"]["rank"] = chosen + 1;
    sim::TrialParams tp = o_.trial;
    tp.record_snapshots = o_.records != TrialRecords::kNone;
    const Stopwatch trial_clock;
    const sim::TrialOutcome out = sim::run_trial(tc.scene, w.object, w.settled, *hand_,
                                                 motion::grasp_from_ranked(g, case_id(j) + " rank 1"), tc.scene.seed, tp);
    r["timing"]["trial_s"] = trial_clock.seconds();
    r["outcome"] = sim::outcome_json(out);
    r["lift_success"] = out.lift_success;
    r["robust_success"] = out.robust_success;
    const std::string why = sim::failure_class(out);
    r["failure"] = why.empty() ? json(nullptr) : json(why);
    const bool keep = o_.records == TrialRecords::kAll || (o_.records == TrialRecords::kFailures && !out.robust_success);
    if (keep) write_records(dir, out, tc, w, r, !out.lift_success || !out.robust_success);
    const bool teaches = o_.self_requires_robust ? out.robust_success : out.lift_success;
    if (j.regime == "10" && teaches) r["self_demonstration"] = save_self(j, w, g, out);
    return r;
  }

  json rank1_json(const RankedGrasp& g, const GraspModel& model) const {
    json k = {{"log_likelihood", g.log_likelihood}, {"log_collision", g.log_collision},
              {"log_hand_config", g.log_hand_config}, {"log_query", g.log_query},
              {"max_penetration_m", g.max_penetration}, {"grasp_view", g.grasp_view}};
    if (g.grasp_view >= 0 && g.grasp_view < static_cast<int>(model.grasp_views.size())) {
      const GraspView& gv = model.grasp_views[static_cast<size_t>(g.grasp_view)];
      if (const std::string* name = model.demonstration_name(gv.grasp)) k["demonstration"] = *name;
    }
    return k;
  }

  void write_records(const fs::path& dir, const sim::TrialOutcome& out, const sim::TestCase& tc, const CaseWorld& w,
                     json& r, bool picture) {
    const fs::path trial = dir / "TRIAL.json";
    const std::string urdf = fs::absolute(hand_->source_path()).string();  // the folder may be merged elsewhere
    TrialRecord rec = sim::make_trial_record(out, tc.scene, w.object, *hand_, urdf);
    json tj = trial_record_to_json(rec);
    tj["outcome"] = r["outcome"];
    write_file_atomic(trial.string(), tj.dump() + "\n");
    r["record"] = "TRIAL.json";
    if (!picture || !o_.pictures) return;
    std::string why;
    if (!render::osmesa_available(&why)) return;
    render::TrialInputs in{rec, *hand_};
    // A grasp that did not lift leaves the object to the pushes, which send it across the
    // table: drawn, they would shrink the rest to specks.
    render::TrialStyle style;
    style.moments = {"pregrasp", "grasp", "closed", "lifted"};
    if (out.lift_success && o_.trial.pushes) style.moments.push_back("pushed");
    render::Picture pic = render::make_trial_picture(in, style);
    pic.legend.insert(pic.legend.begin() + std::min<size_t>(1, pic.legend.size()),
                      render::LegendLine(r.value("failure", std::string("robust failure"))));
    const render::Camera cam = render::frame_picture(pic, 1000, 300);
    render::render_png(render::scene_with_legend(pic, cam), cam, (dir / "failure.png").string());
    r["picture"] = "failure.png";
  }

  // A robust (or, with --at-from lift, lifting) 10-grasp trial as a demonstration for autonomous training.
  std::string save_self(const Job& j, const CaseWorld& w, const RankedGrasp& g, const sim::TrialOutcome& out) const {
    const sim::TestCase& tc = test_case(j);
    SelfDemonstrationSource src;
    src.name = "self-" + sets_[static_cast<size_t>(j.set)].name + "__" + tc.name;
    const fs::path folder = fs::absolute(fs::path(o_.out) / "self" / j.variant / src.name);
    fs::create_directories(folder);
    src.folder = folder.string();
    src.view_path = (folder / "view0.pcd").string();
    src.X_WC = w.view.X_WC;
    src.object_name = tc.scene.object.name;
    fs::copy_file(w.view_path, src.view_path, fs::copy_options::overwrite_existing);
    RankedGrasp taught = g;
    // The posture the fingers stopped in on the object, as a taught demonstration records it
    // (hardware/teach closes to contact), instead of the planned one short of the surface.
    if (o_.self_closed_posture && out.q_closed.size() == g.q.size()) taught.q = out.q_closed;
    save_demonstration(demonstration_from_grasp(taught, *hand_, src));
    return fs::relative(folder, fs::absolute(o_.out)).string();
  }

  void print_progress(const Progress& progress, const Job& j, const json& r, int done, int total, int lifted) const {
    if (!progress.on()) return;
    std::string what = r.value("lift_success", false) ? (r.value("robust_success", false) ? "robust" : "lifted")
                                                      : r["failure"].is_string() ? r["failure"].get<std::string>()
                                                                                 : "failed";
    progress.step(done, total, j.variant + "(" + j.regime + ") " + case_id(j) + ": " + what + " | lifted " +
                                   std::to_string(lifted) + " of " + std::to_string(done));
  }

  const StudyOptions& o_;
  std::vector<sim::TestSet> sets_;
  std::vector<std::string> five_, ten_;
  std::unique_ptr<HandModel> hand_;
  std::vector<Job> jobs_;
  std::map<std::string, TrainedModel> models_;
};

}  // namespace

int run_study(const StudyOptions& options) {
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw InputError("--shard", "must be I/N with 0 <= I < N");
  if (options.testsets.empty()) throw InputError("--testset", "at least one test set is needed");
  // The trial runs the motion the planner checked (experts.open_reach).
  StudyOptions o = options;
  o.trial.reach_style = motion::planned_reach_style(o.plan.experts.open_reach);
  Study study(o);
  return study.run();
}

}  // namespace gengrasp::app
