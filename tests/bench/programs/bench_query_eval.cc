// Query-density evaluation, the annealing loop's inner cost: KernelDensity's
// log_pdf_pose against QueryDensityIndex on the query densities of the
// synthetic cube world (A1 and A4, the paper's N_Q = 5000), at poses like the
// annealing loop's (a kernel's pose moved by about one bandwidth). Prints the
// time per evaluation, what an evaluation visits and the largest difference.
//
//   bench_query_eval [--evals N]
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <string>
#include <vector>

#include "core/cloud/view_prep.h"
#include "core/density/object_view_model.h"
#include "core/density/vmf.h"
#include "core/inference/planner.h"
#include "core/inference/query_density.h"
#include "core/inference/query_index.h"
#include "learning/learning_fixture.h"

using namespace gengrasp;

namespace {

// CPU time of this thread: the machine is shared, wall time would count the others.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Probe {
  std::size_t density;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

// Walks like the annealing loop's: from a kernel's pose, 50 steps of about
// 5 mm and 0.05 rad each, so consecutive evaluations are near each other.
std::vector<Probe> make_probes(const std::vector<QueryDensity>& qds, int n, Rng& rng) {
  std::vector<Probe> out;
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < qds.size(); ++i)
    if (!qds[i].empty()) usable.push_back(i);
  while (static_cast<int>(out.size()) < n && !usable.empty()) {
    Probe pr;
    pr.density = usable[rng.index(usable.size())];
    const KernelDensity& d = qds[pr.density].density;
    const std::size_t j = d.sample_kernel(rng);
    pr.p = d.position(j);
    pr.q = d.orientation(j);
    for (int s = 0; s < 50 && static_cast<int>(out.size()) < n; ++s) {
      pr.p += Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 0.003;
      const Eigen::Vector3d w = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 0.05;
      pr.q = pr.q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
      out.push_back(pr);
      // Drift back towards the kernel, as accepted annealing moves do.
      pr.p = 0.8 * pr.p + 0.2 * d.position(j);
    }
  }
  return out;
}

void run(const char* variant, int evals) {
  auto world = testing::make_learning_world(2);
  const GraspModel model = learn_grasp_model_from_views(world.hand, world.demos, world.views, testing::gripper_params(variant));
  PlanParams p;
  const PointCloud view = testing::cube_on_table_view({0.4, 0.3, 0.4});
  ViewPrepParams prep = p.prep;
  const PreparedView pv = prepare_view(view, prep);
  FeatureParams fp = p.features;
  fp.descriptor = model.variant.descriptor;
  const SurfaceFeatures f = compute_features(pv.object, view.viewpoint(), fp);
  const SurfaceLookup lookup(f, p.distance, p.query.lookup);
  const ObjectViewModel test = build_object_view_model(f);
  const std::vector<QueryDensity> qds = build_query_densities(model, test, lookup, p);
  Rng rng(7);
  const std::vector<Probe> probes = make_probes(qds, evals, rng);

  double sink = 0;
  double t0 = cpu_seconds();
  for (const Probe& pr : probes) sink += std::max(-40.0, qds[pr.density].density.log_pdf_pose(pr.p, pr.q));
  const double t_old = cpu_seconds() - t0;
  t0 = cpu_seconds();
  for (const Probe& pr : probes) sink += std::max(-40.0, qds[pr.density].index.log_pdf(pr.p, pr.q));
  const double t_new = cpu_seconds() - t0;

  QueryIndexStats st;
  double max_diff = 0, max_rel = 0;
  for (const Probe& pr : probes) {
    const double a = qds[pr.density].density.log_pdf_pose(pr.p, pr.q);
    const double b = qds[pr.density].index.log_pdf(pr.p, pr.q, &st);
    if (std::isfinite(a) || std::isfinite(b)) {
      max_diff = std::max(max_diff, std::abs(a - b));
      max_rel = std::max(max_rel, std::abs(a - b) / std::max(1.0, std::abs(a)));
    }
  }
  for (const auto& qd : qds) {
    if (qd.empty()) continue;
    std::printf("  density %d:", qd.prototype);
    for (double deg : {10.0, 15.0, 20.0, 30.0}) {
      const double c = std::cos(deg * M_PI / 180);
      std::vector<Eigen::Quaterniond> leaders;
      std::vector<int> counts;
      for (std::size_t i = 0; i < qd.density.size(); ++i) {
        const Eigen::Quaterniond& q = qd.density.orientation(i);
        bool found = false;
        for (std::size_t k = 0; k < leaders.size() && !found; ++k)
          if (std::abs(leaders[k].dot(q)) >= c) found = true, ++counts[k];
        if (!found) leaders.push_back(q), counts.push_back(1);
      }
      std::sort(counts.rbegin(), counts.rend());
      std::printf(" %g deg: %zu leaders (top %d %d %d)", deg, leaders.size(), counts[0], counts.size() > 1 ? counts[1] : 0, counts.size() > 2 ? counts[2] : 0);
    }
    std::printf("\n");
  }
  std::size_t bytes = 0, kernels = 0;
  for (const auto& q : qds) bytes += q.index.memory_bytes(), kernels += q.index.size();
  const double n = static_cast<double>(probes.size());
  std::printf("%s: %zu densities, %zu kernels, index %.1f MiB | CPU per evaluation: KernelDensity %.3f us, "
              "index %.3f us (x%.1f) | rows %.1f, kernels visited %.1f, first pass kept %.1f, summed %.1f | "
              "max |diff| %.2e (rel %.2e) [%g]\n",
              variant, qds.size(), kernels, bytes / 1048576.0, 1e6 * t_old / n, 1e6 * t_new / n, t_old / t_new,
              st.rows / n, st.visited / n, st.candidates / n, st.summed / n, max_diff, max_rel, sink * 0);
}

}  // namespace

int main(int argc, char** argv) {
  int evals = 200000;
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--evals")) evals = std::atoi(argv[i + 1]);
  for (const char* v : {"A1", "A4"}) run(v, evals);
  return 0;
}
