// The headline benchmark: this program's inference stage times beside the
// paper's Table 9 (Kopicki 2019; two Xeon E5-2650v2, 16 cores), with the
// paper's parameters (N_Q = 5000, H^1 = 50000, K = 500, selection at steps 1
// and 50 keeping 10%).
//
//   bench_plan [--model MODEL --cloud CLOUD] [--runs N] [--threads N]
//
// Without a model it trains A1 and A4 on the synthetic two-finger cube world
// of the unit tests (two demonstrated grasps, two views each) and plans on a
// view of the cube on a table; with a model it plans with that model on the
// given cloud. Each run uses its own seed. Prints per stage the median, min
// and max over the runs of the wall-clock time and the process CPU time (all
// threads: on a shared machine it says what the work cost), the issue's
// targets (2 cores: query densities < 0.5 s, generation + optimisation
// < 1.0 s, peak memory < 1 GiB), and the peak resident memory.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/cloud/cloud_io.h"
#include "core/hand/hand_model.h"
#include "core/inference/planner.h"
#include "core/learning/model_io.h"
#include "learning/learning_fixture.h"

using namespace gengrasp;

namespace {

struct Series {
  std::vector<double> v;
  double median() const {
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    if (s.empty()) return 0.0;
    return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  }
  double min() const { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }
  double max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
};

// Table 9 of the paper: seconds per test object, query densities / generation
// and optimisation, by experiment (training grasps) and variant.
struct PaperRow {
  const char* experiment;
  int grasps;
  double a1_qd, a4_qd, a1_go, a4_go;
};
constexpr PaperRow kTable9[] = {
    {"Exp. 1", 5, 0.41, 7.95, 5.3, 4.52},
    {"Exp. 2", 10, 1.04, 14.47, 6.89, 4.55},
    {"Exp. 3 (AT)", 50, 1.70, 17.77, 8.66, 4.64},
};

void print_stage(const char* name, const Series& wall, const Series& cpu, double target) {
  std::printf("  %-26s wall %7.3f s (min %.3f, max %.3f)   CPU %7.3f s (min %.3f, max %.3f)", name, wall.median(),
              wall.min(), wall.max(), cpu.median(), cpu.min(), cpu.max());
  if (target > 0) std::printf("   target < %.1f s: %s", target, wall.median() < target ? "met" : "NOT met");
  std::printf("\n");
}

void run(const std::string& label, bool is_a4, const GraspModel& model, const HandModel& hand, const PointCloud& view,
         int runs, int threads) {
  PlanParams p;
  p.threads = threads;
  Series qd, qd_cpu, go, go_cpu, gen, opt, sel, total;
  std::size_t cands = 0, prototypes = model.prototypes.size(), proposals = 0, early = 0, terms = 0;
  for (int r = 0; r < runs; ++r) {
    p.seed = static_cast<std::uint64_t>(r + 1);
    const PlanResult res = plan_grasps(model, hand, view, p);
    qd.v.push_back(res.timing.query_densities);
    qd_cpu.v.push_back(res.timing.cpu_query_densities);
    go.v.push_back(res.timing.generation + res.timing.optimisation);
    go_cpu.v.push_back(res.timing.cpu_generation + res.timing.cpu_optimisation);
    gen.v.push_back(res.timing.generation);
    opt.v.push_back(res.timing.optimisation);
    sel.v.push_back(res.timing.selection);
    total.v.push_back(res.timing.total);
    cands = res.candidates.size();
    proposals = res.stats.proposals, early = res.stats.early_rejections, terms = res.stats.link_terms;
  }
  std::printf("%s: trained on %zu demonstrated grasps, %zu grasp-view pairs, %zu prototypes; %zu candidates\n",
              label.c_str(), model.hand_configs.size(), model.grasp_views.size(), prototypes, cands);
  print_stage("query densities", qd, qd_cpu, 0.5);
  print_stage("generation + optimisation", go, go_cpu, 1.0);
  std::printf("  %-26s wall %7.3f s + %.3f s (of which selection %.3f s); whole plan (with view preparation) %.3f s\n",
              "(generation, optimisation)", gen.median(), opt.median(), sel.median(), total.median());
  std::printf("  %-26s %zu proposals, %.0f%% rejected early by the link bounds, %.2f link terms evaluated per proposal\n",
              "(annealing, last run)", proposals, proposals ? 100.0 * static_cast<double>(early) / static_cast<double>(proposals) : 0.0,
              proposals ? static_cast<double>(terms) / static_cast<double>(proposals) : 0.0);
  std::printf("  paper, Table 9, %s:", is_a4 ? "A4" : "A1");
  for (const PaperRow& row : kTable9)
    std::printf("  %s (%d grasps) %.2f s / %.2f s;", row.experiment, row.grasps, is_a4 ? row.a4_qd : row.a1_qd,
                is_a4 ? row.a4_go : row.a1_go);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path, cloud_path;
  int runs = 5, threads = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--model")) model_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--cloud")) cloud_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--runs")) runs = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
  }
  std::printf("bench_plan: paper parameters (N_Q 5000, H1 50000, K 500, selection at 1 and 50 keeping 10%%); "
              "%d runs, %d threads (0 = all); medians.\n"
              "The paper's times (Table 9) are per test object on two 8-core Xeon E5-2650v2.\n",
              runs, threads);
  if (!model_path.empty()) {
    const GraspModel model = load_grasp_model(model_path);
    HandLoadOptions ho;
    ho.load_visual_meshes = false;
    const HandModel hand = load_hand(model.hand_urdf, ho);
    const PointCloud view = load_cloud(cloud_path);
    const std::string v = describe(model.variant);
    run(v, v != "A1" && v != "A2", model, hand, view, runs, threads);
  } else {
    auto world = testing::make_learning_world(2);
    const PointCloud view = testing::cube_on_table_view({0.4, 0.3, 0.4});
    for (const char* v : {"A1", "A4"}) {
      const GraspModel model = learn_grasp_model_from_views(world.hand, world.demos, world.views, testing::gripper_params(v));
      run(v, std::strcmp(v, "A1") != 0, model, world.hand, view, runs, threads);
    }
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double mib = u.ru_maxrss / 1024.0;
  std::printf("peak resident memory: %.1f MiB   target < 1024 MiB: %s\n", mib, mib < 1024 ? "met" : "NOT met");
  return 0;
}
