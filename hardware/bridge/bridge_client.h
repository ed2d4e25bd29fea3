// The client side of the bridge to a real hand controller (protocol.h,
// hardware/bridge/README.md): one connection per execution; send the
// approved trajectory, wait for the acknowledgement, then for the status.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "hardware/bridge/endpoint.h"

namespace gengrasp::hardware {

// The environment variable holding the shared token when --token is not given.
inline constexpr const char* kBridgeTokenEnv = "GENGRASP_BRIDGE_TOKEN";

struct BridgeParams {
  Endpoint endpoint;                     // host 127.0.0.1 unless told otherwise
  bool allow_remote = false;             // connect to an address that is not loopback
  std::string token;                     // shared with the controller, which must check it (non-empty)
  double connect_timeout_s = 5.0;        // s to connect
  double ack_timeout_s = 5.0;            // s from sending the trajectory to its acknowledgement
  double status_timeout_s = 10.0;        // s past the trajectory's duration for the final status
  std::size_t max_line_bytes = 1 << 20;  // a longer reply is outside the protocol
};

// The bridge could not carry the execution through. `accepted`: whether the
// controller had acknowledged (the hand may have moved) when it happened.
class BridgeError : public InputError {
 public:
  BridgeError(const std::string& where, const std::string& what, bool accepted)
      : InputError(where, what), accepted_(accepted) {}
  bool accepted() const { return accepted_; }

 private:
  bool accepted_;
};

// The token: `option` when given, else $GENGRASP_BRIDGE_TOKEN; InputError when neither.
std::string bridge_token(const std::string& option);

class BridgeClient {
 public:
  // Resolves the endpoint; throws InputError for an empty token, a host that
  // does not resolve, or an address that is not loopback without allow_remote.
  explicit BridgeClient(BridgeParams params);
  const std::string& address() const { return address_; }  // HOST:PORT

  // Sends `request` (its "id" names the replies) and returns the controller's
  // status reply, with "ack_s" (round trip to the acknowledgement) and
  // "total_s" added. `duration_s`: how long the motion takes. Throws
  // BridgeError for no connection, a rejection, a reply outside the protocol,
  // or a timeout (sending {"type": "cancel"} first, best effort).
  nlohmann::json exchange(const nlohmann::json& request, double duration_s) const;

 private:
  BridgeParams params_;
  std::vector<ResolvedAddress> addresses_;
  std::string address_;
};

}  // namespace gengrasp::hardware
