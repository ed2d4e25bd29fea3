#include "hardware/bridge/endpoint.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>

#include <cstring>

#include "core/common/error.h"

namespace gengrasp::hardware {

Endpoint parse_endpoint(const std::string& text) {
  Endpoint e;
  std::string port = text;
  if (!text.empty() && text[0] == '[') {
    const size_t close = text.find(']');
    if (close == std::string::npos || close + 1 >= text.size() || text[close + 1] != ':')
      throw InputError(text, "expected [IPV6]:PORT");
    e.host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else if (const size_t colon = text.rfind(':'); colon != std::string::npos) {
    if (text.find(':') != colon) throw InputError(text, "an IPv6 address must be written [ADDRESS]:PORT");
    if (colon > 0) e.host = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  if (port.empty() || port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5)
    throw InputError(text, "expected HOST:PORT with a port number");
  e.port = std::stoi(port);
  if (e.port < 1 || e.port > 65535) throw InputError(text, "the port must be 1 to 65535");
  if (e.host.empty()) throw InputError(text, "empty host");
  return e;
}

bool is_loopback(const sockaddr* a) {
  if (a->sa_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(a);
    return (ntohl(in->sin_addr.s_addr) >> 24) == 127;
  }
  if (a->sa_family == AF_INET6) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(a);
    if (IN6_IS_ADDR_LOOPBACK(&in6->sin6_addr)) return true;
    return IN6_IS_ADDR_V4MAPPED(&in6->sin6_addr) && in6->sin6_addr.s6_addr[12] == 127;
  }
  return false;
}

std::vector<ResolvedAddress> resolve_endpoint(const Endpoint& e) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* list = nullptr;
  const std::string port = std::to_string(e.port);
  const int rc = ::getaddrinfo(e.host.c_str(), port.c_str(), &hints, &list);
  if (rc != 0) throw InputError(endpoint_text(e), std::string("cannot resolve the host: ") + ::gai_strerror(rc));
  std::vector<ResolvedAddress> out;
  for (const addrinfo* a = list; a; a = a->ai_next) {
    ResolvedAddress r;
    std::memcpy(&r.addr, a->ai_addr, a->ai_addrlen);
    r.length = static_cast<socklen_t>(a->ai_addrlen);
    r.loopback = is_loopback(a->ai_addr);
    char buf[INET6_ADDRSTRLEN] = "?";
    const void* src = a->ai_family == AF_INET
                          ? static_cast<const void*>(&reinterpret_cast<sockaddr_in*>(a->ai_addr)->sin_addr)
                          : static_cast<const void*>(&reinterpret_cast<sockaddr_in6*>(a->ai_addr)->sin6_addr);
    ::inet_ntop(a->ai_family, src, buf, sizeof buf);
    r.text = buf;
    out.push_back(r);
  }
  ::freeaddrinfo(list);
  if (out.empty()) throw InputError(endpoint_text(e), "the host has no address");
  return out;
}

std::string endpoint_text(const Endpoint& e) {
  const bool v6 = e.host.find(':') != std::string::npos;
  return (v6 ? "[" + e.host + "]" : e.host) + ":" + std::to_string(e.port);
}

}  // namespace gengrasp::hardware
