#include "hardware/driver/bridge_driver.h"

#include "hardware/bridge/protocol.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/gate_error.h"

namespace gengrasp::hardware {

DriverError BridgeDriver::driver_error(const BridgeError& e) const {
  // BridgeError's message starts with "ADDRESS: "; DriverError names the address again.
  return DriverError(client_.address(), std::string(e.what()).substr(client_.address().size() + 2),
                     e.accepted() ? "unknown" : "no");
}

void BridgeDriver::check_hello(const GateTicket& ticket, const ControllerHello& hello) const {
  const std::string nothing_sent = "; nothing was sent to it past the hello, the hand was not moved";
  const std::string approved = approved_controller(ticket.record());
  if (!approved.empty() && hello.controller != approved)
    throw GateRefusal("controller_mismatch", ticket.approval_path(),
                      "approved for controller '" + approved + "' only, but the controller at " + client_.address() +
                          " says it is '" + hello.controller + "'" + nothing_sent);
  if (hello.hand != ticket.hand().name())
    throw GateRefusal("hand_mismatch", ticket.approval_path(),
                      "the controller '" + hello.controller + "' at " + client_.address() + " drives the hand '" +
                          hello.hand + "', not '" + ticket.hand().name() +
                          "', the hand the grasp was approved for (hand.name)" + nothing_sent);
}

void BridgeDriver::check_world(const GateTicket& ticket) {
  ControllerHello hello;
  try {
    hello = client_.say_hello();
  } catch (const BridgeError& e) {
    throw driver_error(e);
  }
  try {
    check_hello(ticket, hello);
  } catch (const GateRefusal&) {
    client_.close();
    throw;
  }
}

nlohmann::json BridgeDriver::run(const GateTicket& ticket) {
  // The execute request goes only over the connection whose hello was checked.
  if (!client_.connected()) check_world(ticket);
  const nlohmann::json request = execute_request(ticket, token_);
  try {
    nlohmann::json status = client_.exchange(request, ticket.motion().duration);
    status["driver"] = name();
    status["status"] = status["state"];
    status["points"] = request["joint_trajectory"]["points"].size();
    return status;
  } catch (const BridgeError& e) {
    throw driver_error(e);
  }
}

nlohmann::json BridgeDriver::summarise(const nlohmann::json& r) const {
  nlohmann::json s = nlohmann::json::object();
  for (const char* key : {"state", "message", "ack_s", "total_s", "points"})
    if (r.contains(key)) s[key] = r[key];
  return s;
}

nlohmann::json BridgeDriver::describe() const {
  nlohmann::json d = {{"controller", client_.address()}};
  if (client_.hello()) {
    d["controller_id"] = client_.hello()->controller;
    d["controller_hand"] = client_.hello()->hand;
  }
  return d;
}

}  // namespace gengrasp::hardware
