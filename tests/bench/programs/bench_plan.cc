// The headline benchmark: this program's inference stage times beside the
// paper's Table 9 (2x Xeon E5-2650v2, 16 cores), with the paper's parameters
// (N_Q = 5000, H^1 = 50000, K = 500, selection at steps 1 and 50, 10%).
//
//   bench_plan [--model MODEL --cloud CLOUD] [--runs N] [--threads N]
//
// Without a model it trains A1 and A4 on the synthetic two-finger cube world of
// the unit tests and plans on a view of the cube on a table; with a model it
// plans with that model on the given cloud. Prints the median of N runs per
// stage, and the peak resident memory.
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void run(const char* label, const GraspModel& model, const HandModel& hand, const PointCloud& view, int runs,
         int threads, const char* paper_row) {
  PlanParams p;
  p.threads = threads;
  std::vector<double> qd, gen, opt, total;
  std::size_t cands = 0;
  for (int r = 0; r < runs; ++r) {
    p.seed = static_cast<std::uint64_t>(r + 1);
    const PlanResult res = plan_grasps(model, hand, view, p);
    qd.push_back(res.timing.query_densities);
    gen.push_back(res.timing.generation);
    opt.push_back(res.timing.optimisation);
    total.push_back(res.timing.total);
    cands = res.candidates.size();
  }
  std::printf("%-4s %2zu grasps %3zu prototypes | query densities %6.3f s | generation+optimisation %6.3f s "
              "(gen %.3f, opt %.3f) | total %6.3f s | %zu candidates | paper %s\n",
              label, model.hand_configs.size(), model.prototypes.size(), median(qd), median(gen) + median(opt),
              median(gen), median(opt), median(total), cands, paper_row);
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path, cloud_path;
  int runs = 3, threads = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--model")) model_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--cloud")) cloud_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
  }
  std::printf("bench_plan: paper parameters (N_Q 5000, H1 50000, K 500), median of %d runs, %d threads (0 = all)\n",
              runs, threads);
  if (!model_path.empty()) {
    const GraspModel model = load_grasp_model(model_path);
    HandLoadOptions ho;
    ho.load_visual_meshes = false;
    const HandModel hand = load_hand(model.hand_urdf, ho);
    const PointCloud view = load_cloud(cloud_path);
    run(describe(model.variant).c_str(), model, hand, view, runs, threads,
        "Exp.1 (5 grasps): A1 0.41 s / 5.3 s, A4 7.95 s / 4.52 s");
  } else {
    auto world = testing::make_learning_world(2);
    const PointCloud view = testing::cube_on_table_view({0.4, 0.3, 0.4});
    for (const char* v : {"A1", "A4"}) {
      const GraspModel model = learn_grasp_model_from_views(world.hand, world.demos, world.views, testing::gripper_params(v));
      run(v, model, world.hand, view, runs, threads,
          std::strcmp(v, "A1") ? "A4 Exp.1: 7.95 s / 4.52 s" : "A1 Exp.1: 0.41 s / 5.3 s");
    }
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("peak resident memory: %.1f MiB\n", u.ru_maxrss / 1024.0);
  return 0;
}
