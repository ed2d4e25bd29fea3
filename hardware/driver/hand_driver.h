// One interface for every hand: the MuJoCo simulation (sim_driver.h) and a
// real controller behind the TCP bridge (bridge_driver.h). A driver executes
// only a grasp that passed the approval gate: execute takes a GateTicket, which
// only Gate::check makes, and consumes it.
//
// execute (not virtual) keeps the audit: check_world first (a refusal is a
// "refusal" line), then it appends "execution_started" before the driver moves
// anything, then "execution" with the driver's result, or "execution_failed"
// with the error and whether the hand may have moved.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/common/error.h"
#include "hardware/gate/gate.h"

namespace gengrasp::hardware {

// A driver that could not carry the execution through (no controller, no
// acknowledgement, a reply outside the protocol). An InputError: exit 2.
class DriverError : public InputError {
 public:
  // moved: "no" (the hand did not move: nothing was accepted), "unknown".
  DriverError(const std::string& where, const std::string& what, std::string moved = "no")
      : InputError(where, what), moved_(std::move(moved)) {}
  const std::string& moved() const { return moved_; }

 private:
  std::string moved_;
};

class HandDriver {
 public:
  virtual ~HandDriver() = default;
  // "sim", "bridge": the audit log's driver field.
  virtual std::string name() const = 0;

  // Executes the gate-checked grasp and returns the driver's result: the
  // trial outcome (simulation) or the controller's status (bridge). Throws
  // DriverError (or InputError) when the execution could not be done.
  nlohmann::json execute(GateTicket ticket);

 protected:
  virtual nlohmann::json run(const GateTicket& ticket) = 0;
  // Checks that bind the ticket to this driver's world, before anything is logged as started
  // (the simulation: the scene is the one the view shows; the bridge: the controller's hello
  // names the approved controller and hand). Throws GateRefusal, which execute logs as a
  // refusal, or DriverError when the world cannot be reached (logged as "execution_failed").
  virtual void check_world(const GateTicket& /*ticket*/) {}
  // A few fields of the result for the audit line (default: all of it).
  virtual nlohmann::json summarise(const nlohmann::json& result) const { return result; }
  // What the driver adds to every audit line (the scene, the controller address and id).
  virtual nlohmann::json describe() const { return nlohmann::json::object(); }
};

}  // namespace gengrasp::hardware
