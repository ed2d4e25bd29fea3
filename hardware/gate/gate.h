// The approval gate: nothing reaches a hand, simulated or real, unless an
// operator approved that very grasp for that very view, and its motion is safe.
//
// Gate::check reads an approval record and, before anything moves, checks in turn:
//   1. the record is complete, of a known format and version, and intact
//      (record_mac: made by approve with this machine's key, no field edited since)
//                                                               -> bad_record, unknown_version, no_key, tampered
//   2. the GRASPS.json it names is still there with the same content hash,
//      and its candidate of the approved rank is the approved grasp
//      (grasp_hash)                                             -> unapproved
//   3. the view given now is the approved view (content hash)   -> stale_view
//   4. the hand's URDF is the one planned for (content hash)    -> hand_changed
//   5. joint limits, joint velocity limits along the timed trajectory, the
//      path against the table (safety.h)                        -> joint_limit, velocity_limit, table_collision
// The driver then binds the ticket to its world before anything moves
// (HandDriver::check_world: the simulation's scene, the bridge controller's id
// and hand)                                                     -> scene_mismatch, controller_mismatch, hand_mismatch
// A refusal appends a "refusal" line to the audit log and throws GateRefusal
// (an InputError: exit 2). A pass returns the only thing a hand driver
// executes: a GateTicket, which no one but the gate can make.
#pragma once

#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/hand/hand_model.h"
#include "hardware/gate/audit_log.h"
#include "hardware/gate/gate_error.h"
#include "hardware/gate/safety.h"
#include "hardware/gate/timed_trajectory.h"
#include "hardware/motion/grasp.h"

namespace gengrasp::hardware {

// A grasp that passed the gate, with everything a driver needs to move it.
// Move-only; a driver consumes it (HandDriver::execute), so one check permits
// one execution. A moved-from ticket is not valid().
class GateTicket {
 public:
  GateTicket(GateTicket&& other) noexcept;
  GateTicket& operator=(GateTicket&& other) noexcept;
  GateTicket(const GateTicket&) = delete;
  GateTicket& operator=(const GateTicket&) = delete;

  bool valid() const { return valid_; }
  const HandModel& hand() const { return *hand_; }
  const motion::Grasp& grasp() const { return grasp_; }
  const TimedTrajectory& motion() const { return motion_; }
  const TrajectoryTiming& timing() const { return timing_; }
  const nlohmann::json& record() const { return record_; }  // the approval record
  const std::string& approval_path() const { return approval_path_; }
  const std::string& view_path() const { return view_path_; }
  const SafetyReport& safety() const { return safety_; }
  // The table the motion was checked against (the plane n.p + d = 0 GRASPS.json records), or
  // none: the plane z = 0 of the world.
  const std::optional<Eigen::Vector4d>& safety_table() const { return table_; }
  const AuditLog& audit_log() const { return log_; }
  // Fields naming the approval in audit lines: approval, record_hash, grasp_hash, rank, operator.
  nlohmann::json audit_fields() const;

 private:
  friend class Gate;
  GateTicket() : log_("") {}
  bool valid_ = false;
  std::shared_ptr<const HandModel> hand_;
  motion::Grasp grasp_;
  TrajectoryTiming timing_;
  TimedTrajectory motion_;
  nlohmann::json record_;
  std::string approval_path_, view_path_;
  SafetyReport safety_;
  std::optional<Eigen::Vector4d> table_;
  AuditLog log_;
};

struct GateParams {
  SafetyParams safety;
  std::string key_path;  // the approval key that authenticates records (approval_key.h; empty: default)
};

class Gate {
 public:
  explicit Gate(AuditLog log, GateParams params = {}) : log_(std::move(log)), params_(std::move(params)) {}
  const AuditLog& audit_log() const { return log_; }

  // Checks the approval at `approval_path` against the view at `view_path`
  // for execution by `driver` ("sim", "bridge"; for the audit line).
  GateTicket check(const std::string& approval_path, const std::string& view_path, const std::string& driver) const;

  // Appends a refusal of the execution stage that happened outside check (a
  // driver's bad input found before the gate, e.g. a scene that does not load).
  void log_refusal(const std::string& approval_path, const std::string& driver, const std::string& reason,
                   const std::string& message) const;

 private:
  GateTicket check_unlogged(const std::string& approval_path, const std::string& view_path) const;
  AuditLog log_;
  GateParams params_;
};

}  // namespace gengrasp::hardware
