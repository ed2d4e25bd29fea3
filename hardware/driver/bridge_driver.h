// A real hand controller behind the TCP bridge as a hand driver: the
// gate-checked trajectory goes out as the bridge's execute request
// (hardware/bridge/README.md); the result is the controller's status reply.
//
// The controller is bound into the execution check (issue 19): before anything
// that can move the hand is sent, the driver says hello and refuses a
// controller whose id is not the one the approval names (approve --controller)
// or that drives another hand than the approved one.
#pragma once

#include <string>

#include "hardware/bridge/bridge_client.h"
#include "hardware/driver/hand_driver.h"

namespace gengrasp::hardware {

class BridgeDriver : public HandDriver {
 public:
  // Checks the address (loopback unless allow_remote) and the token: InputError.
  explicit BridgeDriver(BridgeParams params) : token_(params.token), client_(std::move(params)) {}

  std::string name() const override { return "bridge"; }
  const std::string& address() const { return client_.address(); }

 protected:
  // Connects and says hello. Refuses (GateRefusal) a controller other than the approved one
  // ("controller_mismatch") or one whose hand is not the approved hand ("hand_mismatch"),
  // closing the connection with nothing sent past the hello. A hello that fails (no
  // connection, a rejection, an answer outside the protocol, a timeout): DriverError, not moved.
  void check_world(const GateTicket& ticket) override;
  nlohmann::json run(const GateTicket& ticket) override;
  nlohmann::json summarise(const nlohmann::json& result) const override;
  // The address, and once the controller said hello, its id and hand.
  nlohmann::json describe() const override;

 private:
  // Throws GateRefusal when `hello` is not a controller the ticket may run on.
  void check_hello(const GateTicket& ticket, const ControllerHello& hello) const;
  DriverError driver_error(const BridgeError& e) const;
  std::string token_;
  BridgeClient client_;
};

}  // namespace gengrasp::hardware
