// A real hand controller behind the TCP bridge as a hand driver: the
// gate-checked trajectory goes out as the bridge's execute request
// (hardware/bridge/README.md); the result is the controller's status reply.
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
  nlohmann::json run(const GateTicket& ticket) override;
  nlohmann::json summarise(const nlohmann::json& result) const override;
  nlohmann::json describe() const override { return {{"controller", client_.address()}}; }

 private:
  std::string token_;
  BridgeClient client_;
};

}  // namespace gengrasp::hardware
