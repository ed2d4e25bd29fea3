#include "hardware/sim/trial/physics_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/random.h"
#include "core/common/stopwatch.h"
#include "hardware/motion/grasp.h"
#include "hardware/sim/mujoco/mujoco_handle.h"

namespace gengrasp::sim {

std::vector<ParamField> physics_check_fields(PhysicsCheckParams& p) {
  ViewProxyParams& v = p.proxy;
  return {field("candidates", p.candidates, "best candidates tried on the stand-in (0: off)", 0, 100),
          field("per_demonstration", p.per_demonstration, "at most this many of one demonstration among the candidates tried (0: no limit)", 0, 100),
          field("reserve", p.reserve, "when none of the best holds, the plan's reserve candidates tried, at most this many", 0, 100),
          field("other_demonstrations", p.other_demonstrations, "when none of the best holds, the best of each demonstration not tried, at most this many more", 0, 100),
          field("jitter_trials", p.jitter_trials, "tries of a candidate that held, with the stand-in moved by `jitter`; chosen only if it held in all", 0, 20),
          field("jitter", p.jitter, "how far the stand-in is moved in those tries [m in x and y, rad / 10 about z]", 0.0, 0.05),
          field("try_all", p.try_all, "try every candidate even after one held (to record them)"),
          field("held_wanted", p.held_wanted, "candidates tried until this many held; of those, the one the pushes moved least is chosen", 1, 100),
          field("friction", p.friction, "sliding friction of the hand and the stand-in in its trials (below 0.6: a margin)", 0.05, 2.0),
          field("require_robust", p.require_robust, "choose the first that holds through the pushes (else: lifts)"),
          field("proxy.cell", v.cell, "edge of the cubes the seen surface is cut into [m]", 0.005, 0.2),
          field("proxy.overlap", v.overlap, "points a cube's piece takes from beyond it [m]", 0.0, 0.05),
          field("proxy.shell", v.shell, "depth of each piece behind the surface, along the rays [m]", 0.0, 0.1),
          field("proxy.back", v.back, "add the guessed unseen back"),
          field("proxy.density", v.density, "of the hull of front and back, for the guessed mass [kg/m^3]", 1.0, 20000.0),
          field("proxy.min_mass", v.min_mass, "lower bound of the guessed mass [kg]", 0.001, 50.0),
          field("proxy.max_mass", v.max_mass, "upper bound of the guessed mass [kg]", 0.001, 50.0),
          field("proxy.rest_height", v.rest_height, "a lowest seen point under this rests on the table [m]", 0.0, 0.2),
          field("proxy.base_band", v.base_band, "points this close to the lowest are carried down to the table [m]", 0.0, 0.05),
          field("proxy.min_piece_points", v.min_piece_points, "fewest points of a piece", 4, 10000),
          field("proxy.max_pieces", v.max_pieces, "most pieces per side", 1, 5000),
          field("proxy.primitives", v.primitives, "a fitted sphere or lying cylinder is the stand-in when it explains the points"),
          field("proxy.fit.tolerance", v.fit.tolerance, "a point this close to the fitted surface is explained by it [m]", 0.0005, 0.02),
          field("proxy.fit.min_inliers", v.fit.min_inliers, "fraction of the points a primitive must explain", 0.5, 1.0),
          field("proxy.fit.min_radius", v.fit.min_radius, "smallest radius of a fitted primitive [m]", 0.001, 0.5),
          field("proxy.fit.max_radius", v.fit.max_radius, "largest radius of a fitted primitive [m]", 0.001, 0.5),
          field("proxy.fit.rest_tolerance", v.fit.rest_tolerance, "a primitive's lowest point is this close to the table [m]", 0.0, 0.05),
          field("proxy.fit.min_facing", v.fit.min_facing, "fraction of the explained points that must face the camera (seen from outside)", 0.0, 1.0),
          field("proxy.fit.horizontal_axes", v.fit.horizontal_axes, "lying-cylinder axis directions tried over half a turn", 1, 720),
          field("proxy.fit.standing_cylinders", v.fit.standing_cylinders, "a standing cylinder (can, tin, tub) may be the stand-in"),
          field("proxy.fit.boxes", v.fit.boxes, "a box standing on the table (carton, block) may be the stand-in"),
          field("proxy.fit.stand_height", v.fit.stand_height, "a standing cylinder's or box's lowest seen point is at most this high [m]", 0.0, 0.1),
          field("proxy.fit.min_box_side", v.fit.min_box_side, "shortest side of a fitted box [m]", 0.001, 0.5),
          field("proxy.fit.max_box_side", v.fit.max_box_side, "longest side of a fitted box [m]", 0.01, 2.0),
          field("proxy.fit.box_yaws", v.fit.box_yaws, "box orientations tried over a quarter turn", 1, 360)};
}

namespace {

// The first `n` candidates to try, in rank order: with a cap per demonstration, a candidate whose
// demonstration already has `cap` before it waits until every other has been taken.
std::vector<int> check_order(const PlanResult& plan, int n, int cap) {
  std::vector<int> order, waiting;
  std::map<std::string, int> taken;
  for (int k = 0; k < static_cast<int>(plan.candidates.size()) && static_cast<int>(order.size()) < n; ++k) {
    if (plan.candidates[static_cast<size_t>(k)].reserve) continue;  // tried only when none held
    int& count = taken[plan.candidates[static_cast<size_t>(k)].demonstration];
    if (cap > 0 && count >= cap) {
      waiting.push_back(k);
      continue;
    }
    ++count;
    order.push_back(k);
  }
  for (std::size_t i = 0; i < waiting.size() && static_cast<int>(order.size()) < n; ++i) order.push_back(waiting[i]);
  return order;
}

}  // namespace

PhysicsCheck physics_check(const PlanResult& plan, const HandModel& hand, const Eigen::Vector3d& p_WCamera,
                           const TrialParams& trial, const PhysicsCheckParams& params, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  PhysicsCheck check;
  const int n = std::min<int>(params.candidates, static_cast<int>(plan.candidates.size()));
  if (n <= 0 || !plan.table || plan.object.empty()) return check;
  std::vector<Eigen::Vector3d> points;
  points.reserve(plan.object.size());
  for (const Eigen::Vector3f& p : plan.object.points) points.push_back(p.cast<double>());
  ViewProxy& proxy = check.proxy;
  try {
    proxy = make_view_proxy(points, plan.table->coefficients, p_WCamera, params.proxy);
  } catch (const InputError&) {
    return check;  // too little to build a stand-in from: keep the ranking
  }
  check.front_pieces = proxy.front_pieces;
  check.back_pieces = proxy.back_pieces;
  check.proxy_mass = proxy.object.mass;
  proxy.object.friction.sliding = params.friction;
  TrialParams tp = trial;
  tp.hand.friction = params.friction;
  tp.pushes = params.require_robust;
  tp.pushes_only_if_lifted = true;  // a stand-in left on the table need not be pushed across it
  tp.record_snapshots = params.record;
  tp.trace_period = 0.0;
  tp.pose_jitter = 0.0;
  tp.physics.max_contacts = std::max(tp.physics.max_contacts, 1000);
  tp.physics.max_constraints = std::max(tp.physics.max_constraints, 2000);
  const QuietMujocoWarnings quiet;  // a stand-in of many pieces is unstable now and then: recorded, not printed
  int first_held = -1;  // the first that held unmoved, chosen when none held moved too
  std::vector<std::size_t> held_tries;  // indices into check.outcomes of the tries that held
  int chosen_try = -1;
  auto try_candidate = [&](int k) {
    motion::Grasp g = motion::grasp_from_ranked(plan.candidates[static_cast<size_t>(k)], "candidate " + std::to_string(k + 1));
    for (Pose& X : g.wrist_path) X = proxy.X_TW * X;
    const TrialOutcome out = run_trial(proxy.scene, proxy.object, proxy.settled, hand, g, seed, tp);
    check.outcomes.push_back(out);
    check.tried.push_back(k);
    auto held_in = [&](const TrialOutcome& o) { return params.require_robust ? o.robust_success : o.lift_success; };
    bool held = held_in(out);
    if (held && first_held < 0) first_held = k;
    TrialParams moved = tp;
    moved.pose_jitter = params.jitter;
    for (int j = 0; held && j < params.jitter_trials; ++j) {
      held = held_in(run_trial(proxy.scene, proxy.object, proxy.settled, hand, g, Rng::stream(seed, 0x51e7 + static_cast<std::uint64_t>(j)).next(), moved));
      ++check.jitter_runs;
    }
    if (held) held_tries.push_back(check.outcomes.size() - 1);
    return held;
  };
  // Without pushes nothing tells held grasps apart: the first that held.
  const int wanted = params.require_robust ? params.held_wanted : 1;
  auto enough = [&] { return static_cast<int>(held_tries.size()) >= wanted && !params.try_all; };
  const std::vector<int> order = check_order(plan, n, params.per_demonstration);
  for (int k : order) {
    if (enough()) break;
    try_candidate(k);
  }
  if (held_tries.empty() || params.try_all) {
    std::set<std::string> demonstrations;
    std::set<int> in_order(order.begin(), order.end());
    for (int k : order) demonstrations.insert(plan.candidates[static_cast<size_t>(k)].demonstration);
    int more = 0;
    for (int k = 0; k < static_cast<int>(plan.candidates.size()) && more < params.other_demonstrations; ++k) {
      if (in_order.count(k) || plan.candidates[static_cast<size_t>(k)].reserve) continue;
      if (!demonstrations.insert(plan.candidates[static_cast<size_t>(k)].demonstration).second) continue;
      ++more;
      try_candidate(k);
      if (enough()) break;
    }
  }
  // None held: the planner's reserve candidates (grasp types whose likelihood is not comparable
  // with the others'), best first, at most params.reserve.
  if (held_tries.empty()) {
    int more = 0;
    for (int k = 0; k < static_cast<int>(plan.candidates.size()) && more < params.reserve; ++k) {
      if (!plan.candidates[static_cast<size_t>(k)].reserve) continue;
      ++more;
      try_candidate(k);
      if (enough()) break;
    }
  }
  // Of the first held_wanted that held, the one the pushes moved least on the stand-in (the
  // better rank on a tie): among grasps that held there, a smaller slip under the pushes predicts
  // holding the real object (AUC 0.63-0.68 on the validation and tuning splits).
  const std::size_t considered = std::min(held_tries.size(), static_cast<std::size_t>(wanted));
  for (std::size_t i = 0; i < considered; ++i) {
    const std::size_t t = held_tries[i];
    if (!check.held ||
        check.outcomes[t].push_displacement_m < check.outcomes[static_cast<std::size_t>(chosen_try)].push_displacement_m) {
      check.held = true;
      chosen_try = static_cast<int>(t);
      check.chosen = check.tried[t];
    }
  }
  if (!check.held && first_held >= 0) check.held = true, check.chosen = first_held;
  // None held: rank 1. (Falling back on the first that lifted there was worse on the tuning split:
  // 35 lifts of 48 against 38.)
  check.seconds = seconds_since(t0);
  return check;
}

void put_chosen_first(PlanResult& plan, int chosen) {
  if (chosen <= 0 || chosen >= static_cast<int>(plan.candidates.size())) return;
  std::rotate(plan.candidates.begin(), plan.candidates.begin() + chosen, plan.candidates.begin() + chosen + 1);
  for (std::size_t i = 0; i < plan.candidates.size(); ++i) plan.candidates[i].rank = static_cast<int>(i) + 1;
}

nlohmann::json physics_check_json(const PhysicsCheck& c, PhysicsCheckParams params) {
  nlohmann::json j = {{"candidates", params.candidates}, {"params", fields_to_json(physics_check_fields(params))},
                      {"tried", nlohmann::json::array()}, {"chosen_rank", c.chosen + 1}, {"held", c.held},
                      {"proxy_mass_kg", c.proxy_mass}, {"jitter_runs", c.jitter_runs}, {"proxy_pieces", c.front_pieces + c.back_pieces},
                      {"seconds", c.seconds}};
  auto fit_json = [](const PrimitiveFit& f, bool with_kind) {
    if (f.kind == PrimitiveFit::Kind::kNone) return nlohmann::json(nullptr);
    nlohmann::json fj = {{"rms_m", f.rms}, {"inliers", f.inliers}, {"facing", f.facing}};
    const bool standing = f.kind == PrimitiveFit::Kind::kCylinder && std::abs(f.axis.z()) > 0.99;
    if (with_kind)
      fj["kind"] = f.kind == PrimitiveFit::Kind::kSphere ? "sphere"
                   : f.kind == PrimitiveFit::Kind::kBox  ? "box"
                   : standing                            ? "standing cylinder"
                                                         : "lying cylinder";
    if (f.kind == PrimitiveFit::Kind::kBox) {
      fj["size_m"] = {f.size.x(), f.size.y(), f.size.z()};
      return fj;
    }
    fj["radius_m"] = f.radius;
    if (f.kind == PrimitiveFit::Kind::kCylinder) fj["length_m"] = f.length;
    if (!with_kind && !standing) fj["lowest_m"] = f.centre.z() - f.radius;
    return fj;
  };
  j["primitive_fits"] = {{"sphere", fit_json(c.proxy.sphere_fit, false)},
                         {"lying_cylinder", fit_json(c.proxy.cylinder_fit, false)}};
  if (params.proxy.fit.standing_cylinders) j["primitive_fits"]["standing_cylinder"] = fit_json(c.proxy.standing_fit, false);
  if (params.proxy.fit.boxes) j["primitive_fits"]["box"] = fit_json(c.proxy.box_fit, false);
  j["proxy_primitive"] = fit_json(c.proxy.primitive, true);
  for (const TrialOutcome& o : c.outcomes)
    j["tried"].push_back(o.robust_success ? "held" : o.lift_success ? "lifted, not robust" : "failed");
  j["tried_ranks"] = nlohmann::json::array();
  for (int k : c.tried) j["tried_ranks"].push_back(k + 1);
  if (c.outcomes.empty())
    j["summary"] = "not run (no table, or too few points for a stand-in): the likelihood's order is kept";
  else
    j["summary"] = std::string(c.held ? "held" : "none held") + " on the stand-in; rank 1 is the likelihood's rank " +
                   std::to_string(c.chosen + 1) + " (" + std::to_string(c.outcomes.size()) + " tried in " +
                   std::to_string(c.seconds) + " s)";
  return j;
}

nlohmann::json check_and_rank(PlanResult& plan, const HandModel& hand, const Eigen::Vector3d& p_WCamera,
                              const TrialParams& trial, const PhysicsCheckParams& params, std::uint64_t seed) {
  const PhysicsCheck c = physics_check(plan, hand, p_WCamera, trial, params, seed);
  put_chosen_first(plan, c.chosen);
  return physics_check_json(c, params);
}

}  // namespace gengrasp::sim
