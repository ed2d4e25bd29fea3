#include "hardware/sim/physics_check.h"

#include <algorithm>
#include <chrono>

#include "core/common/error.h"
#include "hardware/sim/grasp.h"

namespace gengrasp::sim {

PhysicsCheck physics_check(const PlanResult& plan, const HandModel& hand, const Eigen::Vector3d& p_WCamera,
                           const TrialParams& trial, const PhysicsCheckParams& params, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  PhysicsCheck check;
  const int n = std::min<int>(params.candidates, static_cast<int>(plan.candidates.size()));
  if (n <= 0 || !plan.table || plan.object.empty()) return check;
  std::vector<Eigen::Vector3d> points;
  points.reserve(plan.object.size());
  for (const Eigen::Vector3f& p : plan.object.points) points.push_back(p.cast<double>());
  ViewProxy proxy;
  try {
    proxy = make_view_proxy(points, plan.table->coefficients, p_WCamera, params.proxy);
  } catch (const InputError&) {
    return check;  // too little to build a stand-in from: keep the ranking
  }
  check.front_pieces = proxy.front_pieces;
  check.back_pieces = proxy.back_pieces;
  check.proxy_mass = proxy.object.mass;
  TrialParams tp = trial;
  tp.pushes = params.require_robust;
  tp.record_snapshots = false;
  tp.trace_period = 0.0;
  tp.pose_jitter = 0.0;
  tp.physics.max_contacts = std::max(tp.physics.max_contacts, 1000);
  tp.physics.max_constraints = std::max(tp.physics.max_constraints, 2000);
  int first_lift = -1;
  for (int k = 0; k < n; ++k) {
    Grasp g = grasp_from_ranked(plan.candidates[static_cast<size_t>(k)], "candidate " + std::to_string(k + 1));
    for (Pose& X : g.wrist_path) X = proxy.X_TW * X;
    const TrialOutcome out = run_trial(proxy.scene, proxy.object, proxy.settled, hand, g, seed, tp);
    check.outcomes.push_back(out);
    const bool held = params.require_robust ? out.robust_success : out.lift_success;
    if (out.lift_success && first_lift < 0) first_lift = k;
    if (held && !check.held) {
      check.held = true;
      check.chosen = k;
      if (!params.try_all) break;
    }
  }
  if (!check.held && first_lift >= 0) check.chosen = first_lift;
  check.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return check;
}

}  // namespace gengrasp::sim
