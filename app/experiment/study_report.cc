#include "app/experiment/study_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/common/json_input.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/experiment/statistics.h"
#include "core/learning/demonstration.h"
#include "hardware/experiment/failure_class.h"
#include "render/image/png_io.h"
#include "render/plots/plots.h"

namespace gengrasp::app {
namespace fs = std::filesystem;
using nlohmann::json;

std::string condition_name(const std::string& variant, const std::string& regime) {
  return regime == "AT" ? variant + "+AT" : variant + "(" + regime + ")";
}

namespace {

int regime_order(const std::string& r) { return r == "5" ? 0 : r == "10" ? 1 : r == "AT" ? 2 : 3; }

struct Condition {
  std::string name, regime, variant;
  bool operator<(const Condition& o) const {
    return std::make_tuple(regime_order(regime), regime, variant) < std::make_tuple(regime_order(o.regime), o.regime, o.variant);
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string pct(double x) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * x << "%";
  return s.str();
}

std::string num(double x, int digits = 2) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string pvalue(double p) {
  std::ostringstream s;
  if (p < 0.001) s << std::scientific << std::setprecision(1) << p;
  else s << std::fixed << std::setprecision(3) << p;
  return s.str();
}

// Every trial result of the folder, read once.
std::vector<json> read_results(const fs::path& dir) {
  std::vector<json> out;
  const fs::path trials = dir / "trials";
  if (!fs::is_directory(trials)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(trials))
    if (e.is_regular_file() && e.path().filename() == "result.json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    try {
      json r = read_json_file(f.string());
      if (r.value("format", "") != "gengrasp-study-trial") throw InputError(f.string(), "is not a study trial result");
      r["_dir"] = fs::relative(f.parent_path(), dir).string();
      out.push_back(std::move(r));
    } catch (const json::exception& e) {
      throw InputError(f.string(), std::string("cannot be read: ") + e.what());
    }
  }
  return out;
}

// One test set's part of the report (the tables and the outcome grid's cells).
struct SetTables {
  json j;
  std::vector<std::string> case_names;
  std::vector<std::vector<render::CellState>> grid;
};

SetTables set_tables(const std::string& set, const std::vector<Condition>& conds, const std::vector<json>& results) {
  // outcome[cond][case] = result
  std::map<std::string, std::map<std::string, const json*>> by;
  std::map<std::string, json> cases;
  for (const json& r : results) {
    if (r["testset"] != set) continue;
    by[condition_name(r["variant"], r["regime"])][r["case"]] = &r;
    cases[r["case"].get<std::string>()] = {{"name", r["case"]}, {"object", r["object"]}, {"thick", r["thick"]}};
  }
  SetTables t;
  t.j["h2"] = json::array();
  for (const auto& [name, c] : cases) {
    t.j["cases"].push_back(c);
    t.case_names.push_back(name);
  }
  for (const Condition& c : conds) {
    const auto& rs = by[c.name];
    int n = 0, lift = 0, robust = 0;
    std::map<std::string, int> classes;
    json outcomes = json::object(), demos = json::object();
    for (const auto& [cs, r] : rs) {
      ++n;
      const bool l = r->value("lift_success", false), rb = r->value("robust_success", false);
      lift += l;
      robust += rb;
      outcomes[cs] = rb ? "robust" : l ? "lifted" : "failed";
      if ((*r)["failure"].is_string()) {
        ++classes[(*r)["failure"].get<std::string>()];
        json f = {{"condition", c.name}, {"case", cs}, {"class", (*r)["failure"]}};
        if (r->contains("picture")) f["picture"] = (*r)["_dir"].get<std::string>() + "/" + (*r)["picture"].get<std::string>();
        t.j["failures"]["list"].push_back(f);
      }
      if (r->contains("rank1") && (*r)["rank1"].contains("demonstration")) {
        json& d = demos[(*r)["rank1"]["demonstration"].get<std::string>()];
        if (d.is_null()) d = {{"rank1", 0}, {"lifted", 0}};
        d["rank1"] = d.value("rank1", 0) + 1;
        d["lifted"] = d.value("lifted", 0) + (l ? 1 : 0);
      }
    }
    if (n == 0) continue;
    const Proportion pl = wilson_interval(lift, n), pr = wilson_interval(robust, n);
    t.j["table7"].push_back({{"condition", c.name}, {"regime", c.regime}, {"variant", c.variant}, {"trials", n},
                             {"lift", lift}, {"robust", robust}, {"lift_rate", pl.rate}, {"robust_rate", pr.rate},
                             {"lift_ci", {pl.lo, pl.hi}}, {"robust_ci", {pr.lo, pr.hi}}});
    t.j["failures"]["by_class"][c.name] = classes;
    t.j["by_demonstration"][c.name] = demos;
    t.j["outcomes"][c.name] = outcomes;
    std::vector<render::CellState> row;
    for (const std::string& cs : t.case_names) {
      auto it = rs.find(cs);
      row.push_back(it == rs.end() ? render::CellState::kMissing
                                   : it->second->value("lift_success", false) ? render::CellState::kSuccess
                                                                              : render::CellState::kFailure);
    }
    t.grid.push_back(row);
  }
  // Table 8: every pair of conditions, on the cases both ran (lift).
  for (size_t a = 0; a < conds.size(); ++a)
    for (size_t b = a + 1; b < conds.size(); ++b) {
      std::vector<bool> sa, sb;
      for (const auto& [cs, ra] : by[conds[a].name]) {
        auto it = by[conds[b].name].find(cs);
        if (it == by[conds[b].name].end()) continue;
        sa.push_back(ra->value("lift_success", false));
        sb.push_back(it->second->value("lift_success", false));
      }
      if (sa.empty()) continue;
      const PairedCounts pc = paired_counts(sa, sb);
      t.j["mcnemar"].push_back({{"a", conds[a].name}, {"b", conds[b].name}, {"cases", sa.size()},
                                {"both", pc.both}, {"only_a", pc.only_a}, {"only_b", pc.only_b},
                                {"neither", pc.neither}, {"p", mcnemar_exact_p(pc.only_a, pc.only_b)}});
    }
  // H2: A1 against A2 on thick objects whose back is unseen.
  for (const std::string& regime : {std::string("5"), std::string("10")}) {
    const auto& r1 = by[condition_name("A1", regime)];
    const auto& r2 = by[condition_name("A2", regime)];
    std::vector<bool> s1, s2;
    for (const auto& [cs, ra] : r1) {
      auto it = r2.find(cs);
      if (it == r2.end() || !cases[cs].value("thick", false)) continue;
      s1.push_back(ra->value("lift_success", false));
      s2.push_back(it->second->value("lift_success", false));
    }
    if (s1.empty()) continue;
    const PairedCounts pc = paired_counts(s1, s2);
    t.j["h2"].push_back({{"regime", regime}, {"cases", s1.size()}, {"A1", pc.both + pc.only_a},
                         {"A2", pc.both + pc.only_b}, {"only_a", pc.only_a}, {"only_b", pc.only_b},
                         {"p", mcnemar_exact_p(pc.only_a, pc.only_b)}});
  }
  return t;
}

// What training did, per condition: the summaries DIR/models/*.json (one per trained model).
using ModelSummaries = std::map<std::string, std::vector<json>>;
ModelSummaries model_summaries(const fs::path& dir) {
  ModelSummaries by;
  const fs::path models = dir / "models";
  if (fs::is_directory(models))
    for (const auto& e : fs::directory_iterator(models))
      if (e.path().extension() == ".json") {
        const std::string file = e.path().string();
        const json s = read_json_file(file);
        // value() throws type_error for a variant or regime that is not a string: name the file.
        by[interpret_json(file, [&] { return condition_name(s.value("variant", ""), s.value("regime", "")); })]
            .push_back(s);
      }
  return by;
}

json training_table(const ModelSummaries& by, const std::vector<Condition>& conds) {
  json out = json::array();
  for (const Condition& c : conds) {
    auto it = by.find(c.name);
    if (it == by.end()) continue;
    json row = {{"condition", c.name}, {"models", it->second.size()}};
    for (const char* k : {"demonstrations", "grasp_views", "contact_models_nonempty", "contact_models_kept", "prototypes"}) {
      std::vector<double> v;
      for (const json& s : it->second) v.push_back(s.value(k, 0.0));
      row[k] = median(v);
    }
    out.push_back(row);
  }
  return out;
}

json timing_table(const ModelSummaries& models, const std::vector<Condition>& conds, const std::vector<json>& results) {
  json t = json::object();
  double total = 0;
  for (const Condition& c : conds) {
    std::vector<double> qd, go, tr;
    for (const json& r : results) {
      if (condition_name(r["variant"], r["regime"]) != c.name || !r.contains("timing")) continue;
      const json& tm = r["timing"];
      qd.push_back(tm.value("query_densities_s", 0.0));
      go.push_back(tm.value("generation_s", 0.0) + tm.value("optimisation_s", 0.0));
      if (tm.contains("trial_s")) tr.push_back(tm["trial_s"].get<double>());
      total += tm.value("plan_s", 0.0) + tm.value("trial_s", 0.0);
    }
    std::vector<double> train;
    if (auto it = models.find(c.name); it != models.end())
      for (const json& s : it->second) train.push_back(s.value("train_s", 0.0));
    if (qd.empty()) continue;
    t[c.name] = {{"train_s", median(train)}, {"query_densities_s", median(qd)},
                 {"generation_optimisation_s", median(go)}, {"trial_s", median(tr)}};
  }
  t["trials_s"] = total;
  return t;
}

void write_plots(const fs::path& dir, const json& report, const std::map<std::string, SetTables>& sets) {
  fs::create_directories(dir / "plots");
  for (const auto& [name, t] : sets) {
    if (!t.j.contains("table7")) continue;
    std::vector<std::string> groups;
    render::BarSeries lift{"lift", {}}, robust{"robust", {}};
    for (const json& row : t.j["table7"]) {
      groups.push_back(row["condition"]);
      lift.values.push_back(row["lift_rate"]);
      robust.values.push_back(row["robust_rate"]);
    }
    render::write_png(render::bar_chart("Rank-1 success on " + name + " (Table 7)", groups, {lift, robust},
                                        "success"),
                      (dir / "plots" / ("success_" + name + ".png")).string());
    render::write_png(render::outcome_grid("Lift by case on " + name + " (Fig. 16)", groups, t.case_names, t.grid,
                                           t.case_names.size() <= 60 ? 16 : 10),
                      (dir / "plots" / ("dominance_" + name + ".png")).string());
  }
  std::vector<std::string> regimes;
  std::vector<std::vector<render::TimedStage>> stages;
  for (const auto& [cond, v] : report["timing"].items()) {
    if (!v.is_object()) continue;
    regimes.push_back(cond);
    stages.push_back({{"query densities", v.value("query_densities_s", 0.0)},
                      {"generation + optimisation", v.value("generation_optimisation_s", 0.0)},
                      {"trial", std::isfinite(v.value("trial_s", 0.0)) ? v.value("trial_s", 0.0) : 0.0}});
  }
  render::write_png(render::stage_times_chart("Median seconds per trial by stage (Table 9)", regimes, stages),
                    (dir / "plots" / "timing.png").string());
}

void markdown_set(std::ostringstream& md, const std::string& name, const SetTables& t) {
  md << "\n## Test set `" << name << "` (" << t.case_names.size() << " object-pose pairs)\n\n";
  if (!t.j.contains("table7")) return;
  md << "### Rank-1 success (Table 7)\n\n| condition | trials | lift | robust | lift 95% CI |\n|---|---|---|---|---|\n";
  for (const json& r : t.j["table7"])
    md << "| " << r["condition"].get<std::string>() << " | " << r["trials"] << " | " << r["lift"] << " ("
       << pct(r["lift_rate"]) << ") | " << r["robust"] << " (" << pct(r["robust_rate"]) << ") | " << pct(r["lift_ci"][0])
       << " - " << pct(r["lift_ci"][1]) << " |\n";
  md << "\n![success](plots/success_" << name << ".png)\n\n![dominance](plots/dominance_" << name << ".png)\n";
  md << "\n### Paired comparisons, lift (Table 8: two-tailed exact McNemar)\n\n"
        "| A | B | cases | only A | only B | p |\n|---|---|---|---|---|---|\n";
  if (t.j.contains("mcnemar"))
    for (const json& m : t.j["mcnemar"])
      md << "| " << m["a"].get<std::string>() << " | " << m["b"].get<std::string>() << " | " << m["cases"] << " | "
         << m["only_a"] << " | " << m["only_b"] << " | " << pvalue(m["p"]) << " |\n";
  md << "\n### H2: A1 against A2 on thick objects whose back is unseen\n\n";
  if (t.j["h2"].empty()) md << "(no thick cases run with both A1 and A2)\n";
  else {
    md << "| regime | thick cases | A1 lifts | A2 lifts | p |\n|---|---|---|---|---|\n";
    for (const json& h : t.j["h2"])
      md << "| " << h["regime"].get<std::string>() << " | " << h["cases"] << " | " << h["A1"] << " | " << h["A2"]
         << " | " << pvalue(h["p"]) << " |\n";
  }
  md << "\n### Failures by class\n\n| condition |";
  for (const std::string& c : sim::failure_classes()) md << " " << c << " |";
  md << " not planned |\n|---|";
  for (size_t i = 0; i <= sim::failure_classes().size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [cond, classes] : t.j["failures"]["by_class"].items()) {
    md << "| " << cond << " |";
    for (const std::string& c : sim::failure_classes()) md << " " << classes.value(c, 0) << " |";
    md << " " << classes.value("not planned", 0) << " |\n";
  }
  md << "\n### Rank-1 grasps by demonstration (chosen / lifted)\n\n";
  for (const auto& [cond, demos] : t.j["by_demonstration"].items()) {
    md << "- " << cond << ":";
    for (const auto& [d, v] : demos.items()) md << " " << d << " " << v["rank1"] << "/" << v["lifted"] << ";";
    md << "\n";
  }
  if (t.j.contains("failures") && t.j["failures"].contains("list")) {
    md << "\n### Every failure\n\n| condition | case | class | picture |\n|---|---|---|---|\n";
    for (const json& f : t.j["failures"]["list"])
      md << "| " << f["condition"].get<std::string>() << " | " << f["case"].get<std::string>() << " | "
         << f["class"].get<std::string>() << " | "
         << (f.contains("picture") ? "[png](" + f["picture"].get<std::string>() + ")" : std::string("-")) << " |\n";
  }
}

std::string markdown(const json& report, const std::map<std::string, SetTables>& sets) {
  std::ostringstream md;
  md << "# gengrasp study report\n\nThe paper's study (Kopicki 2019, Sec. 7) in simulation: each condition is a "
        "variant on a training regime (5 or 10 demonstrations, or +AT: autonomous training, leave one object out); "
        "the rank-1 grasp of every case, planned from one view, is executed in MuJoCo (simulation.md: friction 0.6, "
        "pushes of 10 x m N). Lift: risen 10 cm and held; robust: also survived the six pushes.\n";
  for (const auto& [name, t] : sets) markdown_set(md, name, t);
  md << "\n## Contact models before and after merging (Fig. 14)\n\n| condition | demonstrations | grasp-view pairs | "
        "contact models | kept | prototypes |\n|---|---|---|---|---|---|\n";
  for (const json& r : report["training"])
    md << "| " << r["condition"].get<std::string>() << " | " << num(r["demonstrations"], 0) << " | "
       << num(r["grasp_views"], 0) << " | " << num(r["contact_models_nonempty"], 0) << " | "
       << num(r["contact_models_kept"], 0) << " | " << num(r["prototypes"], 0) << " |\n";
  md << "\n## Stage timings (Table 9; medians, seconds, this machine)\n\n| condition | training | query densities | "
        "generation + optimisation | trial |\n|---|---|---|---|---|\n";
  for (const auto& [cond, v] : report["timing"].items())
    if (v.is_object())
      md << "| " << cond << " | " << num(v.value("train_s", std::nan(""))) << " | "
         << num(v.value("query_densities_s", std::nan(""))) << " | "
         << num(v.value("generation_optimisation_s", std::nan(""))) << " | " << num(v.value("trial_s", std::nan("")))
         << " |\n";
  md << "\nPlanning and trials took " << num(report["timing"].value("trials_s", 0.0), 0)
     << " s in all.\n\n![timing](plots/timing.png)\n";
  return md.str();
}

// The autonomous-training demonstrations of a shard, saved again in `out` (their paths are
// relative to their folder, so a copy at another depth would point elsewhere).
void rehome_self_demonstrations(const fs::path& shard, const fs::path& out) {
  const fs::path self = shard / "self";
  if (!fs::is_directory(self)) return;
  for (const auto& v : fs::directory_iterator(self))
    for (const auto& e : fs::directory_iterator(v.path())) {
      if (!fs::is_regular_file(e.path() / "demonstration.json")) continue;
      Demonstration d = load_demonstration(e.path().string());
      const fs::path to = fs::absolute(out / "self" / v.path().filename() / e.path().filename());
      d.folder = to.string();
      for (DemonstrationView& view : d.views) view.cloud_path = (to / fs::path(view.cloud_path).filename()).string();
      save_demonstration(d);
    }
}

}  // namespace

json write_study_report(const std::string& dir_s) {
  const fs::path dir(dir_s);
  const std::vector<json> results = read_results(dir);
  std::set<Condition> cs;
  std::set<std::string> set_names;
  for (const json& r : results) {
    cs.insert({condition_name(r["variant"], r["regime"]), r["regime"], r["variant"]});
    set_names.insert(r["testset"].get<std::string>());
  }
  const std::vector<Condition> conds(cs.begin(), cs.end());
  json report = {{"format", "gengrasp-study-report"}, {"version", 1}, {"conditions", json::array()}};
  for (const Condition& c : conds) report["conditions"].push_back(c.name);
  std::map<std::string, SetTables> sets;
  for (const std::string& s : set_names) {
    sets[s] = set_tables(s, conds, results);
    report["testsets"][s] = sets[s].j;
  }
  const ModelSummaries models = model_summaries(dir);
  report["training"] = training_table(models, conds);
  report["timing"] = timing_table(models, conds, results);
  write_plots(dir, report, sets);
  write_file_atomic((dir / "report.json").string(), report.dump(1) + "\n");
  write_file_atomic((dir / "report.md").string(), markdown(report, sets));
  return report;
}

json merge_study(const std::vector<std::string>& shard_dirs, const std::string& out) {
  fs::create_directories(out);
  for (const std::string& d : shard_dirs) {
    if (!fs::is_directory(fs::path(d) / "trials")) throw InputError(d, "is not a study folder (no trials/)");
    for (const char* part : {"trials", "models", "views", "self"}) {
      const fs::path from = fs::path(d) / part;
      if (!fs::is_directory(from)) continue;
      for (const auto& e : fs::recursive_directory_iterator(from)) {
        if (!e.is_regular_file()) continue;
        const fs::path to = fs::path(out) / part / fs::relative(e.path(), from);
        if (fs::exists(to)) {
          if (e.path().filename() == "result.json" &&
              read_json_file(to.string()).value("key", "") != read_json_file(e.path().string()).value("key", ""))
            throw InputError(e.path().string(), "differs from " + to.string() + " (shards run with other settings)");
          continue;
        }
        fs::create_directories(to.parent_path());
        fs::copy_file(e.path(), to);
      }
    }
    rehome_self_demonstrations(d, out);
  }
  return write_study_report(out);
}

}  // namespace gengrasp::app
