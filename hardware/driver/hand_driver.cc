#include "hardware/driver/hand_driver.h"

#include <chrono>
#include <stdexcept>

#include "core/common/stopwatch.h"
#include "hardware/gate/gate_error.h"

namespace gengrasp::hardware {

nlohmann::json HandDriver::execute(GateTicket ticket_in) {
  if (!ticket_in.valid()) throw std::logic_error("HandDriver::execute: the ticket was already used");
  const GateTicket ticket = std::move(ticket_in);
  nlohmann::json fields = ticket.audit_fields();
  fields["driver"] = name();
  // What the driver says about its world, as it stands after check_world (a controller's id is
  // known once it said hello).
  auto describe_into = [this](nlohmann::json& f) {
    const nlohmann::json described = describe();
    for (const auto& [key, value] : described.items()) f[key] = value;
  };
  try {
    check_world(ticket);
  } catch (const GateRefusal& e) {
    nlohmann::json refused = fields;
    describe_into(refused);
    refused["stage"] = "execute";
    log_refusal(ticket.audit_log(), refused, e.reason(), e.what());
    throw;
  } catch (const DriverError& e) {
    // The driver could not reach its world (no controller, a hello rejected or outside the
    // protocol): nothing was started.
    nlohmann::json failed = fields;
    describe_into(failed);
    failed["message"] = e.what();
    failed["moved"] = e.moved();
    ticket.audit_log().append("execution_failed", failed);
    throw;
  }
  describe_into(fields);
  nlohmann::json started = fields;
  started["duration_s"] = ticket.motion().duration;
  started["safety"] = safety_json(ticket.safety());
  ticket.audit_log().append("execution_started", started);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    nlohmann::json result = run(ticket);
    fields["wall_s"] = seconds_since(t0);
    fields["result"] = summarise(result);
    ticket.audit_log().append("execution", fields);
    return result;
  } catch (const DriverError& e) {
    fields["message"] = e.what();
    fields["moved"] = e.moved();
    ticket.audit_log().append("execution_failed", fields);
    throw;
  } catch (const std::exception& e) {
    fields["message"] = e.what();
    fields["moved"] = "unknown";
    ticket.audit_log().append("execution_failed", fields);
    throw;
  }
}

}  // namespace gengrasp::hardware
