#include "hardware/bridge/bridge_client.h"

#include <chrono>
#include <cstdlib>

#include "core/common/json_input.h"
#include "hardware/bridge/line_socket.h"
#include "hardware/bridge/protocol.h"

namespace gengrasp::hardware {
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

// What a reply line says, or why it is outside the protocol.
struct Reply {
  json message;
  std::string problem;  // "" when well formed
};

// `text` with every occurrence of the token replaced by ***: a controller that echoes the token
// (in a reason, a message, or a malformed line) must not get it printed or logged.
std::string redact(std::string text, const std::string& token) {
  if (token.empty()) return text;
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 3))
    text.replace(at, token.size(), "***");
  return text;
}

void redact_strings(json& j, const std::string& token) {
  if (j.is_string()) {
    j = redact(j.get<std::string>(), token);
  } else if (j.is_object() || j.is_array()) {
    for (auto& v : j) redact_strings(v, token);  // depth bounded by parse_json_input
  }
}

// The first 60 characters of a line, for messages, the token removed first (it could straddle
// the cut).
std::string excerpt(const std::string& line, const std::string& token) {
  const std::string clean = redact(line, token);
  return "'" + clean.substr(0, 60) + (clean.size() > 60 ? "...'" : "'");
}

Reply parse_reply(const std::string& line, const std::string& id, const std::string& token) {
  Reply r;
  try {
    r.message = parse_json_input(line, "controller");
  } catch (const InputError&) {
    r.problem = "answered something that is not JSON: " + excerpt(line, token);
    return r;
  }
  redact_strings(r.message, token);
  const std::string why = check_reply(r.message, id);
  if (!why.empty()) r.problem = "answered outside the protocol (" + redact(why, token) + "): " + excerpt(line, token);
  return r;
}

}  // namespace

std::string bridge_token(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv(kBridgeTokenEnv); env && *env) return env;
  throw InputError("--bridge", std::string("no token for the controller: give --token or set $") + kBridgeTokenEnv);
}

BridgeClient::BridgeClient(BridgeParams params) : params_(std::move(params)) {
  address_ = endpoint_text(params_.endpoint);
  if (params_.token.empty()) throw InputError(address_, "the bridge needs a non-empty shared token");
  addresses_ = resolve_endpoint(params_.endpoint);
  if (!params_.allow_remote)
    for (const ResolvedAddress& a : addresses_)
      if (!a.loopback)
        throw InputError(address_, "is not a loopback address (" + a.text +
                                       "): the bridge connects to this machine only unless --allow-remote is given");
}

json BridgeClient::exchange(const json& request, double duration_s) const {
  const std::string id = request.value("id", std::string());
  const Clock::time_point t0 = Clock::now();
  LineSocket s;
  std::string error;
  for (const ResolvedAddress& a : addresses_) {
    s = LineSocket::connect_to(a, params_.connect_timeout_s, &error);
    if (s.is_open()) break;
  }
  if (!s.is_open())
    throw BridgeError(address_, "cannot connect to the controller: " + error + "; the hand was not moved", false);
  if (!s.send_all(request.dump() + "\n", params_.ack_timeout_s, &error))
    throw BridgeError(address_, "cannot send the trajectory: " + error + "; the hand was not moved", false);
  const json cancel = {{"type", "cancel"}, {"id", id}};
  auto give_up = [&](const std::string& what, bool accepted) -> BridgeError {
    std::string ignored;
    if (s.is_open()) s.send_all(cancel.dump() + "\n", 0.2, &ignored);
    return BridgeError(address_, what, accepted);
  };

  // The acknowledgement (or a rejection).
  std::string line;
  const std::string not_moved = "; the hand was not moved";
  switch (s.read_line(&line, params_.ack_timeout_s, params_.max_line_bytes)) {
    case LineSocket::Read::kLine:
      break;
    case LineSocket::Read::kTimeout:
      throw give_up("the controller did not acknowledge within " + seconds_text(params_.ack_timeout_s) +
                        " (connection closed, cancel sent)" + not_moved,
                    false);
    case LineSocket::Read::kClosed:
      throw BridgeError(address_, "the controller closed the connection without acknowledging" + not_moved, false);
    default:
      throw give_up("the controller sent an over-long or unreadable reply" + not_moved, false);
  }
  const Reply ack = parse_reply(line, id, params_.token);
  if (!ack.problem.empty()) throw give_up("the controller " + ack.problem + not_moved, false);
  const std::string type = ack.message["type"].get<std::string>();
  if (type == "reject")
    throw BridgeError(address_,
                      "the controller refused the trajectory: " + ack.message["reason"].get<std::string>() + not_moved,
                      false);
  if (type != "ack") throw give_up("the controller sent a " + type + " before acknowledging" + not_moved, false);
  const double ack_s = since(t0);

  // The status, once the motion is done.
  const double wait = duration_s + params_.status_timeout_s;
  const std::string may_have = "; the hand may have moved";
  switch (s.read_line(&line, wait, params_.max_line_bytes)) {
    case LineSocket::Read::kLine:
      break;
    case LineSocket::Read::kTimeout:
      throw give_up(
          "the controller acknowledged but sent no status within " + seconds_text(wait) + " (cancel sent)" + may_have,
          true);
    case LineSocket::Read::kClosed:
      throw BridgeError(address_, "the controller closed the connection before its status" + may_have, true);
    default:
      throw give_up("the controller sent an over-long or unreadable status" + may_have, true);
  }
  const Reply status = parse_reply(line, id, params_.token);
  if (!status.problem.empty()) throw give_up("the controller " + status.problem + may_have, true);
  if (status.message["type"] != "status")
    throw give_up(
        "the controller sent a " + status.message["type"].get<std::string>() + " instead of its status" + may_have,
        true);
  json out = status.message;
  out["controller"] = address_;
  out["ack_s"] = ack_s;
  out["total_s"] = since(t0);
  return out;
}

}  // namespace gengrasp::hardware
