#include "hardware/sim/trial/physics_close.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "hardware/motion/motion.h"
#include "hardware/sim/mujoco/trial_world.h"

namespace gengrasp::sim {
namespace {

// Links each dof moves: the subtrees below every joint driven by it (its own and its mimics).
std::vector<std::vector<int>> links_moved_by_dof(const HandModel& hand) {
  std::vector<std::vector<int>> out(static_cast<size_t>(hand.num_dof()));
  for (int j = 0; j < hand.num_joints(); ++j) {
    const HandJoint& J = hand.joint(j);
    if (!J.moves() || J.q_source < 0) continue;
    std::vector<int>& links = out[static_cast<size_t>(J.q_source)];
    std::vector<int> stack = {J.child_link};
    while (!stack.empty()) {
      const int l = stack.back();
      stack.pop_back();
      if (std::find(links.begin(), links.end(), l) == links.end()) links.push_back(l);
      for (int c : hand.link(l).children) stack.push_back(c);
    }
  }
  return out;
}

// A dof still closing: what remains when time runs out.
constexpr DofStop kClosing = DofStop::kTimeLimit;

// The closing's state: every dof's target and how far it got.
struct Closing {
  Eigen::VectorXd open, delta, target;
  std::vector<DofStop> stop;   // kClosing while still closing
  std::vector<double> progress;
  std::vector<std::vector<int>> links;

  bool any_closing() const { return std::count(stop.begin(), stop.end(), kClosing) > 0; }

  // Ramps the still-closing dofs to fraction s of the way.
  void ramp(double s) {
    for (size_t d = 0; d < stop.size(); ++d) {
      if (stop[d] != kClosing) continue;
      target[static_cast<Eigen::Index>(d)] = open[static_cast<Eigen::Index>(d)] + s * delta[static_cast<Eigen::Index>(d)];
      progress[d] = s;
      if (s >= 1.0) stop[d] = DofStop::kTarget;
    }
  }

  // Stops every closing (or arrived) dof one of whose links is pressed harder than `threshold`:
  // its target becomes its measured value plus `offset` towards closed. With `regain`, a stopped
  // dof none of whose links is pressed any more gets that target again (it finds the object again).
  void stop_on_touch(const std::vector<double>& force, double threshold, const Eigen::VectorXd& measured,
                     double offset, bool regain) {
    for (size_t d = 0; d < stop.size(); ++d) {
      const Eigen::Index i = static_cast<Eigen::Index>(d);
      if (stop[d] == DofStop::kLeft) continue;
      double pressed = 0.0;  // hardest press on one of its links
      for (int l : links[d]) pressed = std::max(pressed, force[static_cast<size_t>(l)]);
      if (stop[d] != DofStop::kContact) {
        if (pressed <= threshold) continue;
        stop[d] = DofStop::kContact;
      } else if (!regain || pressed > 0.0) {
        continue;  // still on the object: the target stays
      }
      target[i] = measured[i] + (delta[i] > 0 ? offset : -offset);
    }
  }
};

}  // namespace

const char* dof_stop_name(DofStop stop) {
  switch (stop) {
    case DofStop::kLeft: return "left";
    case DofStop::kContact: return "contact";
    case DofStop::kTarget: return "target";
    case DofStop::kTimeLimit: return "time_limit";
  }
  return "?";
}

PhysicsCloseResult close_in_physics(const Scene& scene, const ObjectModel& object, const SettledObject& settled,
                                    const HandModel& hand, const Pose& X_WH, const Eigen::VectorXd& q_open,
                                    const Eigen::VectorXd& q_closed, const PhysicsCloseParams& params) {
  const int n = hand.num_dof();
  const std::string where = scene.path.empty() ? std::string("closing in physics") : scene.path;
  if (q_open.size() != n || q_closed.size() != n)
    throw InputError(where, "closing: joint values do not match hand '" + hand.name() + "'");
  Closing c;
  c.open = clamp_to_limits(hand, q_open);
  c.delta = clamp_to_limits(hand, q_closed) - c.open;
  c.target = c.open;
  c.links = links_moved_by_dof(hand);
  c.progress.assign(static_cast<size_t>(n), 0.0);
  c.stop.assign(static_cast<size_t>(n), DofStop::kLeft);
  double farthest = 0.0;
  for (int d = 0; d < n; ++d) {
    if (std::abs(c.delta[d]) <= params.min_motion) continue;
    c.stop[static_cast<size_t>(d)] = kClosing;
    farthest = std::max(farthest, std::abs(c.delta[d]));
  }

  PhysicsCloseResult r;
  const Pose X_WS = X_WH * make_pose(params.p_HS, Eigen::Quaterniond::Identity());
  const std::string xml =
      hand_world_mjcf(scene, object, settled.X_WO, hand, X_WS, params.hand, params.physics, "close", &r.warnings);
  TrialWorld w(xml, where, hand, params.physics.gravity);
  w.place(X_WS, c.open, settled.X_WO);
  r.initial_penetration_m = w.contacts().deepest;
  const auto run = [&](double seconds, const std::function<void(double)>& each) {
    constexpr double kMaxPhaseTime = 120.0;  // s of simulated time: a phase of hours is refused, not run
    if (!std::isfinite(seconds) || seconds < 0 || seconds > kMaxPhaseTime)
      throw InputError(where, "closing would take " + std::to_string(seconds) + " s of simulated time (at most " +
                                  std::to_string(kMaxPhaseTime) + " s)");
    const long steps = std::lround(seconds / w.dt());
    for (long i = 1; i <= steps; ++i) {
      each(static_cast<double>(i) / static_cast<double>(steps));
      w.step();
      if (w.contacts().hand_table) r.hand_table_contact = true;
    }
  };

  // Move in, fingers open.
  const double distance = params.p_HS.norm();
  if (distance > 0) {
    const double T = std::max(params.min_approach_time, distance / std::max(params.approach_speed, 1e-9));
    run(T, [&](double f) {
      const double s = motion::smoothstep(f);
      Pose X = X_WH;
      X.translation() = (1 - s) * X_WS.translation() + s * X_WH.translation();
      w.command(X, c.open);
    });
  }
  run(params.approach_hold, [&](double) { w.command(X_WH, c.open); });
  r.grasp_penetration_m = w.contacts().deepest;
  const Pose X_WO_grasp = w.object_pose();
  const double t_close = w.time();

  // Close: ramp the targets; stop each dof at its first touch.
  const double rate = farthest > 0 ? std::max(params.joint_speed, 1e-9) / farthest : 0.0;  // progress per second
  const auto touch_step = [&]() {
    w.command(X_WH, c.target);
    w.step();
    if (w.contacts().hand_table) r.hand_table_contact = true;
    const std::vector<double> force = w.object_normal_forces();
    for (double f : force) r.peak_force_n = std::max(r.peak_force_n, f);
    c.stop_on_touch(force, params.touch_force, w.measured_q(), params.hold_offset, params.regain_contact);
  };
  const long max_steps = std::lround(params.time_limit / w.dt());
  for (long i = 1; i <= max_steps && c.any_closing(); ++i) {
    c.ramp(std::min(1.0, static_cast<double>(i) * w.dt() * rate));
    touch_step();
  }
  r.closing_time_s = w.time() - t_close;
  // Hold still; a dof that arrived at its target may still touch as it catches up.
  const long settle_steps = std::lround(params.settle_time / w.dt());
  for (long i = 0; i < settle_steps; ++i) touch_step();

  r.q = clamp_to_limits(hand, w.measured_q());
  const std::vector<double> force = w.object_normal_forces();
  for (int l : w.contacts().object_links) r.touching.push_back({hand.link(l).name, force[static_cast<size_t>(l)]});
  for (int d = 0; d < n; ++d)
    r.dofs.push_back({hand.dof_names()[static_cast<size_t>(d)], c.stop[static_cast<size_t>(d)],
                      c.progress[static_cast<size_t>(d)]});
  motion::motion_between(settled.X_WO, X_WO_grasp, &r.approach_displacement_m, &r.approach_rotation_deg);
  motion::motion_between(X_WO_grasp, w.object_pose(), &r.object_displacement_m, &r.object_rotation_deg);
  r.simulated_time_s = w.time();
  for (const std::string& warning : w.mj().warnings()) r.warnings.push_back("MuJoCo: " + warning);
  return r;
}

nlohmann::json physics_close_json(const PhysicsCloseResult& r) {
  nlohmann::json touching = nlohmann::json::array(), dofs = nlohmann::json::array();
  for (const LinkTouch& t : r.touching) touching.push_back({{"link", t.link}, {"normal_force_n", t.normal_force_n}});
  for (const DofClosing& d : r.dofs)
    dofs.push_back({{"name", d.name}, {"stop", dof_stop_name(d.stop)}, {"progress", d.progress}});
  return {{"touching", touching},
          {"dofs", dofs},
          {"peak_force_n", r.peak_force_n},
          {"approach_displacement_m", r.approach_displacement_m},
          {"approach_rotation_deg", r.approach_rotation_deg},
          {"object_displacement_m", r.object_displacement_m},
          {"object_rotation_deg", r.object_rotation_deg},
          {"initial_penetration_m", r.initial_penetration_m},
          {"grasp_penetration_m", r.grasp_penetration_m},
          {"hand_table_contact", r.hand_table_contact},
          {"closing_time_s", r.closing_time_s},
          {"simulated_time_s", r.simulated_time_s},
          {"warnings", r.warnings}};
}

}  // namespace gengrasp::sim
