// A stand-in for a real hand controller, for tests: listens on 127.0.0.1 on
// an ephemeral port and answers bridge requests (protocol.h) in one of a few
// ways. It moves nothing; it counts what it would have executed.
//
// Every connection starts with the hello: it checks the token (a reject,
// "wrong token", otherwise) and answers with its id and hand. The behaviours
// below are what it does with the execute request that follows.
#pragma once

#include <atomic>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace gengrasp::hardware {

enum class FakeBehaviour {
  kCorrect,        // checks the token and the request: ack + status, or reject
  kGarbage,        // answers a line that is not JSON
  kWrongReply,     // answers JSON for another request id
  kSilent,         // never answers (never acknowledges)
  kAckThenSilent,  // acknowledges, then never sends a status
  kOtherVersion,   // replies (after the hello) claiming protocol version 2
  kOtherProtocol,  // replies (after the hello) of another protocol name
  kNumberMessage,  // a succeeded status whose message is a number
  kEchoToken,      // rejects, quoting the token it was sent in its reason
  kSilentHello,    // never answers the hello
};

struct FakeControllerParams {
  std::string token = "fake-token";  // the token it expects
  FakeBehaviour behaviour = FakeBehaviour::kCorrect;
  std::string final_state = "succeeded";  // the status it reports
  double execute_time_s = 0.0;            // s between ack and status ("moving")
  std::string controller_id = "fake-controller";  // the id its hello gives
  std::string hand = "five_finger";               // the hand its hello says it drives
  // Sent as it is, instead of the hello answer above (for malformed hellos); the token is not
  // checked then. It goes on with the execute request should the client send one.
  std::optional<nlohmann::json> hello_reply;
};

class FakeController {
 public:
  // Starts listening (throws std::runtime_error when it cannot) and serving in a thread.
  explicit FakeController(FakeControllerParams params = {});
  ~FakeController();  // stops the thread and closes the socket
  FakeController(const FakeController&) = delete;
  FakeController& operator=(const FakeController&) = delete;

  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  int connections() const { return connections_; }
  int handled() const { return handled_; }    // connections served to their end (closed)
  int executed() const { return executed_; }  // requests acknowledged and reported done
  int rejected() const { return rejected_; }  // hellos and requests rejected
  int cancels() const { return cancels_; }
  int lines_after_hello() const { return after_hello_; }  // lines received after answering a hello
  // Hellos received (the token replaced by "***").
  std::vector<nlohmann::json> hellos() const;
  // Requests received after a hello (the token replaced by "***").
  std::vector<nlohmann::json> requests() const;

 private:
  void serve();
  void handle(int fd);
  FakeControllerParams params_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int> connections_{0}, handled_{0}, executed_{0}, rejected_{0}, cancels_{0}, after_hello_{0};
  mutable std::mutex mutex_;
  std::vector<nlohmann::json> hellos_, requests_;
  std::thread thread_;
};

}  // namespace gengrasp::hardware
