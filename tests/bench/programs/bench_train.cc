// The training benchmark (issue 5, "Speed"): learn_grasp_model on 10
// demonstrations x 7 views (aim: under 10 s) and on 50 demonstrations, the
// autonomous-training size (aim: under 60 s), and how the number of contact
// models before selection, after selection and after merging grows with the
// number of demonstrations (the paper's Fig. 14).
//
//   bench_train [--cache DIR] [--sizes 5,10,20,50] [--runs N] [--threads N]
//               [--seed N] [--full50] [--json PATH]
//
// Preparation (untimed, cached in DIR, default build/bench_train_cache): a pool
// of demonstrations taught in simulation from the five bundled specs
// (assets/demos/*.json). Demonstration i uses spec i mod 5 on its scene with the
// object turned by a seeded yaw about z and shifted by up to 3 cm on the table
// (i < 5: the bundled pose); the spec's wrist pose is in the object frame, so
// each is a new demonstration of the same grasp type, with its own views and
// clouds. The rotated scenes and specs are written beside the demonstrations;
// a demonstration already in the cache is reused (delete DIR after changing the
// bundled specs). Teaching skips the MuJoCo trial (the bundled specs are
// checked to lift elsewhere).
//
// Sets: N demonstrations = the first N of the pool, 7 views each, except the
// 50 set: like the paper's autonomous training (Exp. 3, one view per
// self-generated grasp) its first 5 keep 7 views and the other 45 keep one
// (view 0; teaching with "views": 1 captures exactly that view). --full50 also
// times 50 x 7.
//
// Timed: learn_grasp_model (view loading and features included, as `gengrasp
// train` runs it) with A4, and A1 on 10 x 7; the median of --runs runs of wall
// and process CPU time, the learner's stage times of the median run, and the
// peak resident memory while training that set.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/learning/learner.h"
#include "hardware/teach/teach.h"

using namespace gengrasp;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kSpecs[] = {"pinch-support", "power-box", "handle", "pinch", "power-tube"};
constexpr int kNumSpecs = 5;

struct Args {
  std::string cache = "build/bench_train_cache";
  std::vector<int> sizes = {5, 10, 20, 50};
  int runs = 3;
  int threads = 2;
  std::uint64_t seed = 1;
  bool full50 = false;
  std::string json_path;
};

std::vector<int> parse_sizes(const char* s) {
  std::vector<int> out;
  for (const char* p = s; *p;) {
    out.push_back(std::atoi(p));
    while (*p && *p != ',') ++p;
    if (*p == ',') ++p;
  }
  return out;
}

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--full50")) a.full50 = true;
    else if (!std::strcmp(argv[i], "--cache") && has_value) a.cache = argv[++i];
    else if (!std::strcmp(argv[i], "--sizes") && has_value) a.sizes = parse_sizes(argv[++i]);
    else if (!std::strcmp(argv[i], "--runs") && has_value) a.runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--threads") && has_value) a.threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && has_value) a.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--json") && has_value) a.json_path = argv[++i];
    else {
      std::fprintf(stderr, "bench_train: unknown argument '%s'\n", argv[i]);
      std::exit(2);
    }
  }
  return a;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return json::parse(in);
}

void write_json(const fs::path& p, const json& j) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << j.dump(2) << "\n";
}

// Writes demonstration i's scene (the spec's scene with the object turned by
// `yaw` about z and shifted by `shift`) and spec (pointing at that scene) into
// `dir`; returns the spec's path. Paths inside are made absolute.
fs::path write_variant(const fs::path& spec_in, const fs::path& dir, const std::string& stem, double yaw,
                       const Eigen::Vector2d& shift) {
  json spec = read_json(spec_in);
  const fs::path base = spec_in.parent_path();
  const fs::path scene_in = fs::absolute(base / spec.at("scene").get<std::string>()).lexically_normal();
  json scene = read_json(scene_in);
  if (!scene.at("object").is_string())
    throw std::runtime_error(scene_in.string() + ": expected the object as a file path");
  scene["object"] = fs::absolute(scene_in.parent_path() / scene["object"].get<std::string>()).lexically_normal().string();
  json& pose = scene["pose"];
  const auto& q = pose.at("q");
  const Eigen::Quaterniond q0(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
  const Eigen::Quaterniond q1 = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * q0.normalized();
  pose["q"] = {q1.w(), q1.x(), q1.y(), q1.z()};
  pose["p"][0] = pose["p"][0].get<double>() + shift.x();
  pose["p"][1] = pose["p"][1].get<double>() + shift.y();
  const fs::path scene_out = dir / "scenes" / (stem + ".json");
  write_json(scene_out, scene);
  spec["name"] = stem;
  spec["scene"] = fs::absolute(scene_out).string();
  spec["hand"] = fs::absolute(base / spec.at("hand").get<std::string>()).lexically_normal().string();
  const fs::path spec_out = dir / "specs" / (stem + ".json");
  write_json(spec_out, spec);
  return spec_out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The pool of `count` demonstrations, taught into the cache when missing.
std::vector<Demonstration> prepare_pool(const Args& a, int count) {
  const fs::path dir = fs::path(a.cache) / ("seed" + std::to_string(a.seed));
  const fs::path demos_in = fs::path(GENGRASP_SOURCE_DIR) / "assets" / "demos";
  std::vector<Demonstration> pool;
  int taught = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "d%02d_%s", i, kSpecs[i % kNumSpecs]);
    const fs::path out = dir / "demos" / stem;
    if (!fs::exists(out / "demonstration.json")) {
      Rng rng = Rng::stream(a.seed, static_cast<std::uint64_t>(i));
      const bool bundled = i < kNumSpecs;
      const double yaw = bundled ? 0.0 : rng.uniform(0.0, 2.0 * M_PI);
      const Eigen::Vector2d shift = bundled ? Eigen::Vector2d::Zero()
                                            : Eigen::Vector2d(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03));
      const fs::path spec = write_variant(demos_in / (std::string(kSpecs[i % kNumSpecs]) + ".json"), dir, stem, yaw, shift);
      hardware::TeachOptions opts;
      opts.run_trial = false;
      const auto t = std::chrono::steady_clock::now();
      const hardware::TeachResult r = hardware::teach(spec.string(), out.string(), opts);
      std::printf("  taught %s: yaw %5.1f deg, shift (%+.3f, %+.3f) m, %d touching links, %zu views (%.1f s)\n",
                  stem, yaw * 180.0 / M_PI, shift.x(), shift.y(), r.touching_links, r.demo.views.size(),
                  seconds_since(t));
      std::fflush(stdout);
      ++taught;
    }
    pool.push_back(load_demonstration(out.string()));
  }
  std::printf("demonstrations: %d in %s (%d taught now, %.1f s; %d reused)\n", count, dir.string().c_str(), taught,
              seconds_since(t0), count - taught);
  return pool;
}

struct Set {
  std::string label;
  std::vector<Demonstration> demos;
  int views = 0;  // in all
};

// The first n of the pool; demonstrations from `one_view_from` on keep only view 0.
Set make_set(const std::vector<Demonstration>& pool, int n, int one_view_from) {
  Set s;
  for (int i = 0; i < n && i < static_cast<int>(pool.size()); ++i) {
    Demonstration d = pool[static_cast<size_t>(i)];
    if (i >= one_view_from) d.views.resize(1);
    s.views += static_cast<int>(d.views.size());
    s.demos.push_back(std::move(d));
  }
  const bool mixed = one_view_from < n;
  s.label = mixed ? std::to_string(one_view_from) + "x7+" + std::to_string(n - one_view_from) + "x1"
                  : std::to_string(n) + "x7";
  return s;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Peak resident memory since the last reset, in MiB (VmHWM; Linux).
double peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

// Resets the peak so that it covers what follows only (Linux >= 4.0); false if it cannot.
bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

json stages_json(const LearnTiming& t) {
  return {{"views", t.views},         {"contact_models", t.contact_models}, {"hand_configs", t.hand_configs},
          {"selection", t.selection}, {"distances", t.distances},           {"clustering", t.clustering},
          {"prototypes", t.prototypes}, {"total", t.total}};
}

// Times learn_grasp_model on one set; prints one line and returns its record.
json bench_set(const HandModel& hand, const Set& set, const char* variant, const Args& a) {
  LearnParams params;
  params.variant = variant_preset(variant);
  params.threads = a.threads;
  const bool rss_reset = reset_peak_rss();
  std::vector<double> wall, cpu;
  std::vector<GraspModel> models;
  for (int r = 0; r < a.runs; ++r) {
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    GraspModel m = learn_grasp_model(hand, set.demos, params);
    wall.push_back(seconds_since(t0));
    cpu.push_back(cpu_seconds() - c0);
    m.contact_models.clear();  // keep the statistics, not the kernels
    m.prototypes.clear();
    models.push_back(std::move(m));
  }
  // The stage times of the run whose wall time is the median.
  std::vector<size_t> order(wall.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return wall[x] < wall[y]; });
  const GraspModel& m = models[order[order.size() / 2]];
  const LearnTiming& t = m.timing;
  const int kept = static_cast<int>(m.prototype_of.size());
  const int protos = kept ? *std::max_element(m.prototype_of.begin(), m.prototype_of.end()) + 1 : 0;
  const double rss = peak_rss_mib();
  std::printf("%-3s %-10s %3zu demos %3d views | wall %7.3f s  cpu %7.3f s | views %6.3f  contacts %6.3f  "
              "hand-config %5.3f  selection %5.3f  distances %6.3f  AP %6.3f  prototypes %6.3f | "
              "%4d -> %4d -> %3d | peak RSS %.0f MiB%s\n",
              variant, set.label.c_str(), set.demos.size(), set.views, median(wall), median(cpu), t.views,
              t.contact_models, t.hand_configs, t.selection, t.distances, t.clustering, t.prototypes,
              m.candidate_contact_models, kept, protos, rss, rss_reset ? "" : " (whole process)");
  std::fflush(stdout);
  return {{"variant", variant},
          {"set", set.label},
          {"demonstrations", set.demos.size()},
          {"views", set.views},
          {"runs", a.runs},
          {"wall_s", {{"median", median(wall)}, {"all", wall}}},
          {"cpu_s", {{"median", median(cpu)}, {"all", cpu}}},
          {"stages_s", stages_json(t)},
          {"contact_models_before_selection", m.candidate_contact_models},
          {"contact_models_kept", kept},
          {"prototypes", protos},
          {"grasp_view_pairs", m.grasp_views.size()},
          {"peak_rss_mib", rss},
          {"peak_rss_covers", rss_reset ? "this set" : "whole process"}};
}

void print_fig14(const json& rows) {
  std::printf("\nFig. 14 (A4): contact models by number of demonstrations\n");
  std::printf("%-12s %6s %6s %24s %22s %11s\n", "set", "demos", "views", "non-empty (before sel.)",
              "kept after selection", "prototypes");
  for (const auto& r : rows) {
    if (r["variant"] != "A4") continue;
    std::printf("%-12s %6d %6d %24d %22d %11d\n", r["set"].get<std::string>().c_str(), r["demonstrations"].get<int>(),
                r["views"].get<int>(), r["contact_models_before_selection"].get<int>(),
                r["contact_models_kept"].get<int>(), r["prototypes"].get<int>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  const int pool_size = *std::max_element(a.sizes.begin(), a.sizes.end());
  std::printf("bench_train: median of %d runs, %d threads; targets: 10x7 under 10 s, 50 under 60 s\n", a.runs,
              a.threads);
  const std::vector<Demonstration> pool = prepare_pool(a, pool_size);
  HandLoadOptions ho;
  ho.wrist_link = pool.front().wrist_link;
  ho.load_visual_meshes = false;
  const HandModel hand = load_hand(pool.front().hand_urdf, ho);
  std::printf("hand '%s': %zu contact links\n\n", hand.name().c_str(), hand.contact_links().size());

  json rows = json::array();
  for (int n : a.sizes) {
    // The autonomous-training size: 5 taught with 7 views, the rest one view each.
    const bool at_size = n >= 50;
    rows.push_back(bench_set(hand, make_set(pool, n, at_size ? kNumSpecs : n), "A4", a));
    if (at_size && a.full50) rows.push_back(bench_set(hand, make_set(pool, n, n), "A4", a));
    if (n == 10) rows.push_back(bench_set(hand, make_set(pool, n, n), "A1", a));
  }
  print_fig14(rows);
  if (!a.json_path.empty()) {
    write_json(fs::path(a.json_path),
               {{"benchmark", "bench_train"}, {"threads", a.threads}, {"runs", a.runs}, {"seed", a.seed},
                {"hardware_concurrency", std::thread::hardware_concurrency()}, {"sets", rows}});
    std::printf("wrote %s\n", a.json_path.c_str());
  }
  return 0;
}
