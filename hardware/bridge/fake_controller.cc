#include "hardware/bridge/fake_controller.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "core/common/constant_time.h"
#include "core/common/json_input.h"
#include "hardware/bridge/line_socket.h"
#include "hardware/bridge/protocol.h"

namespace gengrasp::hardware {
using nlohmann::json;

namespace {
constexpr double kSlice = 0.02;  // s: how often the serving thread looks at the stop flag
}

FakeController::FakeController(FakeControllerParams params) : params_(std::move(params)) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("fake controller: socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;  // ephemeral
  socklen_t len = sizeof a;
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 4) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error("fake controller: cannot listen on 127.0.0.1: " + why);
  }
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { serve(); });
}

FakeController::~FakeController() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  ::close(listen_fd_);
}

std::vector<json> FakeController::hellos() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hellos_;
}

std::vector<json> FakeController::requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}

void FakeController::serve() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(kSlice * 1000)) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    ++connections_;
    handle(fd);
    ++handled_;
  }
}

namespace {

// `line` as JSON (an empty object when it is not), and a copy with the token replaced by "***".
json parse_message(const std::string& line, json* logged) {
  json m;
  try {
    m = parse_json_input(line, "client");
  } catch (const InputError&) {
    m = json::object();
  }
  *logged = m;
  if (logged->is_object() && logged->contains("token")) (*logged)["token"] = "***";
  return m;
}

bool token_matches(const json& m, const std::string& token) {
  return m.is_object() && m.contains("token") && m["token"].is_string() &&
         constant_time_equal(m["token"].get<std::string>(), token);
}

}  // namespace

// One connection: a hello, then one request, answered as the behaviour says.
void FakeController::handle(int fd) {
  LineSocket s(fd);
  std::string line, error;
  bool greeted = false;  // a hello was answered: lines after it are counted
  auto read = [&](std::string* out) {  // a line, or false once the client went away or we stop
    while (!stop_) {
      const LineSocket::Read r = s.read_line(out, kSlice);
      if (r == LineSocket::Read::kLine) {
        if (greeted) ++after_hello_;
        return true;
      }
      if (r != LineSocket::Read::kTimeout) return false;
    }
    return false;
  };
  auto send_raw = [&](const json& j) { s.send_all(j.dump() + "\n", 1.0, &error); };
  auto send = [&](json j) {
    j["protocol"] = params_.behaviour == FakeBehaviour::kOtherProtocol ? "ros-bridge" : kBridgeProtocol;
    j["version"] = params_.behaviour == FakeBehaviour::kOtherVersion ? kBridgeVersion + 1 : kBridgeVersion;
    send_raw(j);
  };
  auto wait_for_close = [&] {
    std::string more;
    while (read(&more))
      if (more.find("\"cancel\"") != std::string::npos) ++cancels_;
  };

  // The hello: who it is and which hand it drives, once the token checks.
  if (!read(&line)) return;
  json logged;
  const json hello = parse_message(line, &logged);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hellos_.push_back(logged);
  }
  if (params_.behaviour == FakeBehaviour::kSilentHello) return wait_for_close();
  if (params_.hello_reply) {
    send_raw(*params_.hello_reply);
  } else {
    const std::string problem = check_hello_request(hello);
    const bool token_ok = token_matches(hello, params_.token);
    if (!problem.empty() || !token_ok) {
      ++rejected_;
      send_raw({{"protocol", kBridgeProtocol},
                {"version", kBridgeVersion},
                {"type", "reject"},
                {"reason", !problem.empty() ? problem : "wrong token"}});
      return;
    }
    send_raw({{"protocol", kBridgeProtocol},
              {"version", kBridgeVersion},
              {"type", "hello"},
              {"controller", params_.controller_id},
              {"hand", params_.hand}});
  }
  greeted = true;

  // The execute request.
  if (!read(&line)) return;
  const json request = parse_message(line, &logged);
  const std::string id = request.is_object() && request.contains("id") && request["id"].is_string()
                             ? request["id"].get<std::string>()
                             : "";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requests_.push_back(logged);
  }
  switch (params_.behaviour) {
    case FakeBehaviour::kGarbage:
      s.send_all("<<garbage, not json>>\n", 1.0, &error);
      return wait_for_close();
    case FakeBehaviour::kWrongReply:
      send({{"type", "ack"}, {"id", id + "-other"}});
      return wait_for_close();
    case FakeBehaviour::kSilent:
      return wait_for_close();
    default:
      break;
  }
  const std::string problem = check_execute_request(request);
  const bool token_ok = token_matches(request, params_.token);
  if (params_.behaviour == FakeBehaviour::kEchoToken) {
    const std::string sent = request.is_object() ? request.value("token", std::string()) : "";
    send({{"type", "reject"}, {"id", id}, {"reason", "token " + sent + " is not ours"}});
    return;
  }
  if (!problem.empty() || !token_ok) {
    ++rejected_;
    send({{"type", "reject"}, {"id", id}, {"reason", !token_ok ? "wrong token" : problem}});
    return;
  }
  send({{"type", "ack"}, {"id", id}});
  if (params_.behaviour == FakeBehaviour::kAckThenSilent) return wait_for_close();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(params_.execute_time_s);
  while (!stop_ && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ++executed_;
  const size_t points = request["joint_trajectory"]["points"].size();
  send({{"type", "status"},
        {"id", id},
        {"state", params_.final_state},
        {"message", params_.behaviour == FakeBehaviour::kNumberMessage
                        ? json(static_cast<int>(points))
                        : json("fake controller: executed " + std::to_string(points) + " points")}});
}

}  // namespace gengrasp::hardware
