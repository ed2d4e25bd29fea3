#include "hardware/sim/trial/grasp_trial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/pose_json.h"
#include "core/common/random.h"
#include "hardware/motion/motion.h"
#include "hardware/sim/mujoco/trial_world.h"

namespace gengrasp::sim {
namespace {

// The object's pose in the palm (wrist) frame.
Pose object_in_palm(const TrialWorld& w) { return w.wrist_pose().inverse() * w.object_pose(); }

Pose jittered(const Pose& X, double jitter, std::uint64_t seed) {
  if (jitter <= 0) return X;
  Rng rng = Rng::stream(seed, 0x7121a1);
  Pose J = X;
  J.translation() += Eigen::Vector3d(rng.normal(0, jitter), rng.normal(0, jitter), 0);
  J.linear() = Eigen::AngleAxisd(rng.normal(0, 10.0 * jitter), Eigen::Vector3d::UnitZ()) * J.linear();
  return J;
}

// One run of the protocol at params.physics.timestep.
TrialOutcome run_trial_once(const Scene& scene, const ObjectModel& object, const SettledObject& settled,
                            const HandModel& hand, const motion::Grasp& grasp, std::uint64_t seed,
                            const TrialParams& params) {
  if (grasp.wrist_path.empty()) throw InputError(grasp.where, "grasp has no wrist pose");
  const int n = hand.num_dof();
  if (grasp.pregrasp.size() != n || grasp.grasp.size() != n || grasp.squeeze.size() != n)
    throw InputError(grasp.where, "grasp joint values do not match hand '" + hand.name() + "'");
  const Pose X_WO0 = jittered(settled.X_WO, params.pose_jitter, seed);

  std::vector<std::string> notes;
  const std::string xml = hand_world_mjcf(scene, object, X_WO0, hand, grasp.wrist_path.front(), params.hand,
                                          params.physics, "trial", &notes);
  TrialWorld w(xml, grasp.where, hand, params.physics.gravity);
  TrialOutcome out;

  // Pre-grasp: everything placed, at rest; what overlaps now is the grasp's fault.
  w.place(grasp.wrist_path.front(), grasp.pregrasp, X_WO0);
  out.initial_penetration_m = w.contacts().deepest;
  const int trace_every = params.trace_period > 0 ? std::max(1, static_cast<int>(std::lround(params.trace_period / w.dt()))) : 0;
  // Frames on the frame period's clock (each at the first step at or past its time).
  const bool record_frames = params.record_snapshots && params.frame_period > 0;
  double next_frame = 0.0;
  // Each link's contact force on the object, averaged over the steps since the last frame
  // (instant by instant soft contacts chatter), at its force-weighted mean point.
  const std::size_t n_links = static_cast<std::size_t>(hand.num_links());
  std::vector<Eigen::Vector3d> force_sum(record_frames ? n_links : 0, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> point_sum(force_sum.size(), Eigen::Vector3d::Zero());
  std::vector<double> weight_sum(force_sum.size(), 0.0);
  int steps_since_frame = 0;
  auto record_frame = [&](const char* phase) {
    TrialSnapshot frame = w.snapshot(phase);
    for (std::size_t l = 0; l < n_links; ++l) {
      if (weight_sum[l] > 0)
        frame.forces.push_back({point_sum[l] / weight_sum[l], force_sum[l] / std::max(1, steps_since_frame)});
      force_sum[l].setZero(), point_sum[l].setZero(), weight_sum[l] = 0.0;
    }
    steps_since_frame = 0;
    out.frames.push_back(std::move(frame));
  };
  long step_count = 0;
  bool watch_table = true;  // hand-table contacts count until the lift starts
  auto run_for = [&](const char* phase, double seconds, const std::function<void(double)>& each) {
    // Bounded in simulated time: a motion of hours (a joint turned 2^31 rad) is refused, not run.
    if (!std::isfinite(seconds) || seconds < 0 || seconds > params.max_phase_time)
      throw InputError(grasp.where, std::string("the trial's ") + phase + " would take " + std::to_string(seconds) +
                                        " s of simulated time (at most " + std::to_string(params.max_phase_time) + " s)");
    const int steps = static_cast<int>(std::lround(seconds / w.dt()));
    for (int i = 1; i <= steps; ++i) {
      each(static_cast<double>(i) / steps);
      w.step();
      ++step_count;
      if (record_frames) {
        for (const TrialWorld::LinkForce& c : w.object_contact_forces()) {
          const auto l = static_cast<std::size_t>(c.link);
          force_sum[l] += c.force.f_W;
          point_sum[l] += c.force.f_W.norm() * c.force.p_W;
          weight_sum[l] += c.force.f_W.norm();
        }
        ++steps_since_frame;
      }
      if (record_frames && w.time() + 1e-9 >= next_frame) {
        record_frame(phase);
        next_frame += params.frame_period * std::max(1.0, std::floor((w.time() - next_frame) / params.frame_period) + 1);
      }
      const bool record = trace_every > 0 && step_count % trace_every == 0;
      if (!watch_table && !record) continue;
      const TrialWorld::Contacts c = w.contacts();
      if (watch_table && c.hand_table) out.hand_table_contact = true;
      if (record) out.trace.push_back({w.time(), phase, w.wrist_pose(), w.object_pose(), c.object_points});
    }
  };
  auto snapshot = [&](const char* moment) {
    if (params.record_snapshots) out.snapshots.push_back(w.snapshot(moment));
  };
  snapshot("pregrasp");
  run_for("pregrasp", params.pregrasp_time, [&](double) {});

  // Reach along the path, the fingers open (or moving to the grasp shape: a blended reach).
  const motion::WristPathInterpolator path(grasp.wrist_path);
  const motion::ReachAndClose T = motion::reach_and_close_times(
      hand, grasp, path.length(),
      {params.reach_style, params.reach_speed, params.min_reach_time, params.shape_time, params.close_time,
       params.joint_speed_fraction, params.default_velocity_limit});
  const bool open_reach = params.reach_style == motion::ReachStyle::kOpenReach;
  run_for("reach", T.reach, [&](double f) {
    const double s = motion::smoothstep(f);
    w.command(path.at(s), open_reach ? grasp.pregrasp : grasp.pregrasp + s * (grasp.grasp - grasp.pregrasp));
  });
  const Pose X_reached = path.at(1.0);
  if (open_reach)
    run_for("shape", T.shape, [&](double f) {
      w.command(X_reached, grasp.pregrasp + motion::smoothstep(f) * (grasp.grasp - grasp.pregrasp));
    });
  snapshot("grasp");
  motion::motion_between(X_WO0, w.object_pose(), &out.reach_displacement_m, &out.reach_rotation_deg);
  const Pose X_grasp = grasp.wrist_path.back();
  // Close towards the squeeze configuration; the actuators' force bounds limit the grip.
  run_for("close", T.close, [&](double f) {
    w.command(X_grasp, grasp.grasp + motion::smoothstep(f) * (grasp.squeeze - grasp.grasp));
  });
  run_for("grip", params.close_hold, [&](double) { w.command(X_grasp, grasp.squeeze); });
  snapshot("closed");
  out.closed_contact_links = static_cast<int>(w.contacts().object_links.size());
  out.X_WH_reached = w.wrist_pose();
  out.q_closed = clamp_to_limits(hand, w.measured_q());
  out.wrist_error_m = (out.X_WH_reached.translation() - X_grasp.translation()).norm();
  const Pose X_PO_closed = object_in_palm(w);

  // Lift, then hold; table contacts from here on are expected (the object leaves it).
  watch_table = false;
  Pose X_lift = X_grasp;
  run_for("lift", params.lift_time, [&](double f) {
    X_lift.translation() = X_grasp.translation() + Eigen::Vector3d(0, 0, params.lift_height * motion::smoothstep(f));
    w.command(X_lift, grasp.squeeze);
  });
  run_for("hold", params.hold_time, [&](double) { w.command(X_lift, grasp.squeeze); });
  snapshot("lifted");
  const TrialWorld::Contacts held = w.contacts();
  for (int l : held.object_links) out.links_in_contact.push_back(hand.link(l).name);
  std::sort(out.links_in_contact.begin(), out.links_in_contact.end());
  // At the centre of mass: the object frame's origin rises when an object only tips about it.
  const Pose X_WO_held = w.object_pose();
  out.object_rise_m = (X_WO_held * object.com).z() - (X_WO0 * object.com).z();
  const Eigen::Vector3d up_O = X_WO0.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double cos_tilt = std::clamp((X_WO_held.linear() * up_O).z(), -1.0, 1.0);
  out.object_tilt_deg = std::acos(cos_tilt) * 180.0 / M_PI;
  out.tipped_over = out.object_tilt_deg > params.tipped_over_deg;
  out.lift_success = out.object_rise_m >= params.lift_success_height && !held.object_links.empty();

  // Pushes: 10 x m newtons along each axis in turn, measured against the palm.
  const bool push = params.pushes && (out.lift_success || !params.pushes_only_if_lifted);
  if (push) {
    const Pose X_PO_held = object_in_palm(w);
    const Eigen::Vector3d dirs[6] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                     -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    const char* names[6] = {"push+x", "push-x", "push+y", "push-y", "push+z", "push-z"};
    for (int k = 0; k < 6; ++k) {
      w.push(params.push_force_per_kg * object.mass * dirs[k]);
      run_for(names[k], params.push_time, [&](double) { w.command(X_lift, grasp.squeeze); });
      double disp, rot;
      motion::motion_between(X_PO_held, object_in_palm(w), &disp, &rot);
      out.push_displacement_m = std::max(out.push_displacement_m, disp);
      out.push_rotation_deg = std::max(out.push_rotation_deg, rot);
    }
    w.push(Eigen::Vector3d::Zero());
    snapshot("pushed");
  }
  motion::motion_between(X_PO_closed, object_in_palm(w), &out.object_displacement_m, &out.object_rotation_deg);
  const bool still_held = !w.contacts().object_links.empty();
  out.pushes_run = push;
  out.robust_success = out.lift_success && push && still_held &&
                       out.push_displacement_m < params.max_displacement &&
                       out.push_rotation_deg < params.max_rotation_deg;
  out.simulated_time_s = w.time();
  out.timestep_s = w.dt();
  out.unstable = w.mj().blew_up();
  out.warnings = notes;
  for (const std::string& warning : w.mj().warnings()) out.warnings.push_back("MuJoCo: " + warning);
  return out;
}

}  // namespace

TrialOutcome run_trial(const Scene& scene, const ObjectModel& object, const SettledObject& settled,
                       const HandModel& hand, const motion::Grasp& grasp, std::uint64_t seed, const TrialParams& params) {
  if (params.unstable_retries < 0 || params.unstable_retries > 4)
    throw InputError(grasp.where, "unstable_retries must lie in [0, 4]");
  TrialParams p = params;
  std::vector<std::string> reruns;
  for (int attempt = 0;; ++attempt) {
    TrialOutcome out = run_trial_once(scene, object, settled, hand, grasp, seed, p);
    if (!out.unstable || attempt >= params.unstable_retries) {
      out.warnings.insert(out.warnings.begin(), reruns.begin(), reruns.end());
      return out;
    }
    char note[160];
    std::snprintf(note, sizeof note, "the simulation blew up at timestep %g s (MuJoCo: bad qacc): run again at %g s",
                  p.physics.timestep, 0.5 * p.physics.timestep);
    reruns.push_back(note);
    p.physics.timestep *= 0.5;
  }
}

nlohmann::json outcome_json(const TrialOutcome& o, bool trace) {
  nlohmann::json j = {{"lift_success", o.lift_success},
          {"robust_success", o.robust_success},
          {"robustness", !o.pushes_run ? "not tested" : o.robust_success ? "robust" : "not robust"},
          {"object_displacement_m", o.object_displacement_m},
          {"object_rotation_deg", o.object_rotation_deg},
          {"links_in_contact", o.links_in_contact},
          {"initial_penetration_m", o.initial_penetration_m},
          {"object_rise_m", o.object_rise_m},
          {"object_tilt_deg", o.object_tilt_deg},
          {"tipped_over", o.tipped_over},
          {"push_displacement_m", o.push_displacement_m},
          {"push_rotation_deg", o.push_rotation_deg},
          {"hand_table_contact", o.hand_table_contact},
          {"reach_displacement_m", o.reach_displacement_m},
          {"reach_rotation_deg", o.reach_rotation_deg},
          {"closed_contact_links", o.closed_contact_links},
          {"wrist_reached", pose_to_json(o.X_WH_reached)},
          {"wrist_error_m", o.wrist_error_m},
          {"simulated_time_s", o.simulated_time_s},
          {"timestep_s", o.timestep_s},
          {"unstable", o.unstable},
          {"warnings", o.warnings}};
  if (trace) {
    nlohmann::json t = nlohmann::json::array();
    for (const TrialSample& s : o.trace)
      t.push_back({{"t", s.time}, {"phase", s.phase}, {"wrist", pose_to_json(s.X_WH)},
                   {"object", pose_to_json(s.X_WO)}, {"contacts", s.hand_object_contacts}});
    j["trace"] = t;
  }
  return j;
}

TrialRecord make_trial_record(const TrialOutcome& o, const Scene& scene, const ObjectModel& object,
                              const HandModel& hand, const std::string& hand_urdf) {
  TrialRecord r;
  r.hand_name = hand.name();
  r.hand_urdf = hand_urdf;
  r.object_name = object.name;
  r.object_vertices = object.visual.vertices;
  r.object_faces = object.visual.triangles;
  r.table_size = scene.table.size;
  r.table_center = scene.table.center;
  r.table_thickness = scene.table.thickness;
  r.lift_success = o.lift_success;
  r.robust_success = o.robust_success;
  r.object_rise_m = o.object_rise_m;
  r.snapshots = o.snapshots;
  r.frames = o.frames;
  return r;
}

}  // namespace gengrasp::sim
