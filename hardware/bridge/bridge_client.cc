#include "hardware/bridge/bridge_client.h"

#include <chrono>
#include <cstdlib>
#include <functional>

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

// `check`: check_reply for a request's id, or check_hello_reply; `to` says what was answered
// ("" or " the hello"), for messages.
Reply parse_reply(const std::string& line, const std::string& token,
                  const std::function<std::string(const json&)>& check, const std::string& to = "") {
  Reply r;
  try {
    r.message = parse_json_input(line, "controller");
  } catch (const InputError&) {
    r.problem = "answered" + to + " something that is not JSON: " + excerpt(line, token);
    return r;
  }
  redact_strings(r.message, token);
  const std::string why = check(r.message);
  if (!why.empty())
    r.problem = "answered" + to + " outside the protocol (" + redact(why, token) + "): " + excerpt(line, token);
  return r;
}

// Closes the client's connection when it goes out of scope, unless released (an exchange ends
// with it, thrown or not; a hello keeps it open only once answered).
struct CloseAtExit {
  BridgeClient& client;
  bool armed = true;
  void release() { armed = false; }
  ~CloseAtExit() {
    if (armed) client.close();
  }
};

const std::string kNotMoved = "; the hand was not moved";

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

void BridgeClient::close() { socket_.close(); }

ControllerHello BridgeClient::say_hello() {
  close();
  hello_.reset();
  connected_at_ = Clock::now();
  std::string error;
  for (const ResolvedAddress& a : addresses_) {
    socket_ = LineSocket::connect_to(a, params_.connect_timeout_s, &error);
    if (socket_.is_open()) break;
  }
  if (!socket_.is_open())
    throw BridgeError(address_, "cannot connect to the controller: " + error + kNotMoved, false);
  CloseAtExit close_unless_greeted{*this};
  if (!socket_.send_all(hello_request(params_.token).dump() + "\n", params_.ack_timeout_s, &error))
    throw BridgeError(address_, "cannot send the hello: " + error + kNotMoved, false);
  std::string line;
  switch (socket_.read_line(&line, params_.ack_timeout_s, params_.max_line_bytes)) {
    case LineSocket::Read::kLine:
      break;
    case LineSocket::Read::kTimeout:
      throw BridgeError(address_,
                        "the controller did not answer the hello within " + seconds_text(params_.ack_timeout_s) +
                            " (connection closed)" + kNotMoved,
                        false);
    case LineSocket::Read::kClosed:
      throw BridgeError(address_, "the controller closed the connection without answering the hello" + kNotMoved,
                        false);
    default:
      throw BridgeError(address_, "the controller sent an over-long or unreadable answer to the hello" + kNotMoved,
                        false);
  }
  const Reply answer = parse_reply(line, params_.token, check_hello_reply, " the hello");
  if (!answer.problem.empty()) throw BridgeError(address_, "the controller " + answer.problem + kNotMoved, false);
  if (answer.message["type"] == "reject")
    throw BridgeError(address_,
                      "the controller refused the hello: " + answer.message["reason"].get<std::string>() + kNotMoved,
                      false);
  hello_ = ControllerHello{answer.message["controller"].get<std::string>(), answer.message["hand"].get<std::string>()};
  close_unless_greeted.release();
  return *hello_;
}

json BridgeClient::exchange(const json& request, double duration_s) {
  if (!socket_.is_open() || !hello_) say_hello();
  CloseAtExit close_at_exit{*this};
  LineSocket& s = socket_;
  const std::string id = request.value("id", std::string());
  std::string error;
  const Clock::time_point sent_at = Clock::now();
  if (!s.send_all(request.dump() + "\n", params_.ack_timeout_s, &error))
    throw BridgeError(address_, "cannot send the trajectory: " + error + kNotMoved, false);
  const json cancel = {{"type", "cancel"}, {"id", id}};
  auto give_up = [&](const std::string& what, bool accepted) -> BridgeError {
    std::string ignored;
    if (s.is_open()) s.send_all(cancel.dump() + "\n", 0.2, &ignored);
    return BridgeError(address_, what, accepted);
  };
  auto check = [&id](const json& reply) { return check_reply(reply, id); };

  // The acknowledgement (or a rejection).
  std::string line;
  switch (s.read_line(&line, params_.ack_timeout_s, params_.max_line_bytes)) {
    case LineSocket::Read::kLine:
      break;
    case LineSocket::Read::kTimeout:
      throw give_up("the controller did not acknowledge within " + seconds_text(params_.ack_timeout_s) +
                        " (connection closed, cancel sent)" + kNotMoved,
                    false);
    case LineSocket::Read::kClosed:
      throw BridgeError(address_, "the controller closed the connection without acknowledging" + kNotMoved, false);
    default:
      throw give_up("the controller sent an over-long or unreadable reply" + kNotMoved, false);
  }
  const Reply ack = parse_reply(line, params_.token, check);
  if (!ack.problem.empty()) throw give_up("the controller " + ack.problem + kNotMoved, false);
  const std::string type = ack.message["type"].get<std::string>();
  if (type == "reject")
    throw BridgeError(address_,
                      "the controller refused the trajectory: " + ack.message["reason"].get<std::string>() + kNotMoved,
                      false);
  if (type != "ack") throw give_up("the controller sent a " + type + " before acknowledging" + kNotMoved, false);
  const double ack_s = since(sent_at);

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
  const Reply status = parse_reply(line, params_.token, check);
  if (!status.problem.empty()) throw give_up("the controller " + status.problem + may_have, true);
  if (status.message["type"] != "status")
    throw give_up(
        "the controller sent a " + status.message["type"].get<std::string>() + " instead of its status" + may_have,
        true);
  json out = status.message;
  out["controller"] = address_;
  out["controller_id"] = hello_->controller;
  out["ack_s"] = ack_s;
  out["total_s"] = since(connected_at_);
  return out;
}

}  // namespace gengrasp::hardware
