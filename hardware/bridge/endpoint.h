// Where the bridge connects: HOST:PORT, loopback unless told otherwise.
#pragma once

#include <sys/socket.h>

#include <string>
#include <vector>

namespace gengrasp::hardware {

struct Endpoint {
  std::string host = "127.0.0.1";  // the default: this machine only
  int port = 0;
};

// "HOST:PORT", "[IPV6]:PORT", ":PORT" or "PORT" (host 127.0.0.1). Throws
// InputError naming `text` for a missing or out-of-range port.
Endpoint parse_endpoint(const std::string& text);

struct ResolvedAddress {
  sockaddr_storage addr{};
  socklen_t length = 0;
  std::string text;       // numeric address, for messages
  bool loopback = false;  // 127.0.0.0/8, ::1 or ::ffff:127.0.0.0/104
};

// The endpoint's addresses (TCP). Throws InputError when the host does not resolve.
std::vector<ResolvedAddress> resolve_endpoint(const Endpoint& endpoint);

bool is_loopback(const sockaddr* address);

// "HOST:PORT" ("[HOST]:PORT" for IPv6).
std::string endpoint_text(const Endpoint& endpoint);

}  // namespace gengrasp::hardware
