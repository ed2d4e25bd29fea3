// The client side of the bridge to a real hand controller (protocol.h,
// hardware/bridge/README.md): one connection per execution; say hello (the
// controller names itself and its hand), send the approved trajectory, wait
// for the acknowledgement, then for the status.
#pragma once

#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "hardware/bridge/endpoint.h"
#include "hardware/bridge/line_socket.h"

namespace gengrasp::hardware {

// The environment variable holding the shared token when --token is not given.
inline constexpr const char* kBridgeTokenEnv = "GENGRASP_BRIDGE_TOKEN";

struct BridgeParams {
  Endpoint endpoint;                     // host 127.0.0.1 unless told otherwise
  bool allow_remote = false;             // connect to an address that is not loopback
  std::string token;                     // shared with the controller, which must check it (non-empty)
  double connect_timeout_s = 5.0;        // s to connect
  double ack_timeout_s = 5.0;            // s from sending the hello, or the trajectory, to its answer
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

// Who the controller says it is, in its answer to the hello.
struct ControllerHello {
  std::string controller;  // its id (an approval may be bound to it: approve --controller)
  std::string hand;        // the name of the hand it drives (the URDF's robot name)
};

class BridgeClient {
 public:
  // Resolves the endpoint; throws InputError for an empty token, a host that
  // does not resolve, or an address that is not loopback without allow_remote.
  explicit BridgeClient(BridgeParams params);
  const std::string& address() const { return address_; }  // HOST:PORT

  // Connects and says hello; returns the controller's answer (kept: hello()).
  // Nothing that can move the hand has been sent yet. Throws BridgeError (not
  // accepted) for no connection, a rejection (a wrong token), an answer outside
  // the protocol, or a timeout.
  ControllerHello say_hello();
  // The answer to the last hello, if any (kept after the connection closes).
  const std::optional<ControllerHello>& hello() const { return hello_; }
  // Whether a connection (answered hello) is open.
  bool connected() const { return socket_.is_open(); }

  // Sends `request` (its "id" names the replies) on the connection say_hello
  // opened (connecting and saying hello first when none is open) and returns
  // the controller's status reply, with "controller" (HOST:PORT),
  // "controller_id", "ack_s" (from sending the request to its
  // acknowledgement) and "total_s" (from connecting) added. `duration_s`: how
  // long the motion takes. Throws BridgeError for no connection, a rejection,
  // a reply outside the protocol, or a timeout (sending {"type": "cancel"}
  // first, best effort). The connection is closed afterwards.
  nlohmann::json exchange(const nlohmann::json& request, double duration_s);

  // Closes the connection without sending anything more (a controller that is
  // not the approved one gets nothing past the hello).
  void close();

 private:
  BridgeParams params_;
  std::vector<ResolvedAddress> addresses_;
  std::string address_;
  LineSocket socket_;
  std::optional<ControllerHello> hello_;
  std::chrono::steady_clock::time_point connected_at_;
};

}  // namespace gengrasp::hardware
