#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>
#include <utility>
#include <vector>

#include "../../expect_error.h"
#include "core/common/constant_time.h"
#include "../gate_test_util.h"
#include "hardware/bridge/bridge_client.h"
#include "hardware/bridge/endpoint.h"
#include "hardware/bridge/fake_controller.h"
#include "hardware/bridge/protocol.h"
#include "hardware/driver/bridge_driver.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/gate.h"

using namespace gengrasp;
using namespace gengrasp::hardware;
using nlohmann::json;

namespace {

// An approved grasp that keeps the fingers still, timed to last about 0.1 s,
// so round trips are quick; tickets from the gate on demand.
struct BridgeFixture {
  test::TempDir dir;
  std::string view = dir / "view.pcd", grasps = dir / "grasps.json", approval = dir / "approval.json";
  std::string log = dir / "audit.jsonl";
  // `controller`: the one controller the approval may run on (approve --controller; "": any).
  explicit BridgeFixture(const std::string& controller = "") {
    const HandModel& hand = test::five_finger();
    test::write_view(view, "bridge");
    test::write_grasps(grasps, test::five_finger_urdf(), view, {test::still_grasp(hand)}, hand);
    ApprovalRequest r;
    r.grasps_path = grasps;
    r.view_path = view;
    r.out_path = approval;
    r.operator_name = "carol";
    r.timing.pregrasp_time = 0.0;
    r.timing.min_reach_time = 0.05;
    r.timing.reach_speed = 1.0;
    r.timing.close_time = 0.05;
    r.timing.close_hold = 0.0;
    r.controller = controller;
    approve_grasp(r, AuditLog(log));
  }
  GateTicket ticket() const { return Gate(AuditLog(log)).check(approval, view, "bridge"); }
};

BridgeParams params_for(const FakeController& c, const std::string& token) {
  BridgeParams p;
  p.endpoint = parse_endpoint(c.address());
  p.token = token;
  p.connect_timeout_s = 1.0;
  p.ack_timeout_s = 0.25;
  p.status_timeout_s = 0.25;
  return p;
}

// Runs the driver and returns its DriverError's message ("" when it succeeded).
std::string failure(BridgeDriver& d, GateTicket t, std::string* moved = nullptr) {
  try {
    d.execute(std::move(t));
  } catch (const DriverError& e) {
    if (moved) *moved = e.moved();
    return e.what();
  }
  return "";
}

// Runs the driver and returns the GateRefusal it throws (fails the test when it executes).
struct Refused {
  std::string reason, message;
};
Refused refusal(BridgeDriver& d, GateTicket t) {
  try {
    d.execute(std::move(t));
  } catch (const GateRefusal& e) {
    return {e.reason(), e.what()};
  }
  ADD_FAILURE() << "the driver executed";
  return {};
}

// Waits (at most 2 s) until the controller has served `n` connections to their end.
void wait_handled(const FakeController& c, int n = 1) {
  for (int i = 0; i < 200 && c.handled() < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(c.handled(), n);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Endpoint, ParsesHostAndPortDefaultingToLoopback) {
  EXPECT_EQ(parse_endpoint("7000").host, "127.0.0.1");
  EXPECT_EQ(parse_endpoint(":7000").port, 7000);
  EXPECT_EQ(parse_endpoint("robot:7001").host, "robot");
  EXPECT_EQ(parse_endpoint("[::1]:7002").host, "::1");
  EXPECT_EQ(endpoint_text(parse_endpoint("[::1]:7002")), "[::1]:7002");
  const std::pair<const char*, const char*> bad[] = {
      {"", "expected HOST:PORT with a port number"},        {"host:", "expected HOST:PORT with a port number"},
      {"host:0", "the port must be 1 to 65535"},            {"host:70000", "the port must be 1 to 65535"},
      {"host:http", "expected HOST:PORT with a port number"}, {"::1:7000", "an IPv6 address must be written"},
      {"[::1]7000", "expected [IPV6]:PORT"}};
  for (const auto& refusal : bad) {
    const char* endpoint = refusal.first;
    EXPECT_THROW_MESSAGE(parse_endpoint(endpoint), InputError, refusal.second) << endpoint;
  }
}

TEST(Endpoint, NonLoopbackNeedsAllowRemote) {
  BridgeParams p;
  p.token = "t";
  p.endpoint = parse_endpoint("192.0.2.10:7000");  // TEST-NET-1: never connected to
  try {
    BridgeClient c(p);
    FAIL() << "a non-loopback address was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "not a loopback address")) << e.what();
    EXPECT_TRUE(contains(e.what(), "--allow-remote")) << e.what();
  }
  p.allow_remote = true;
  EXPECT_NO_THROW(BridgeClient c(p));
  for (const char* loopback : {"127.0.0.1:7000", "127.3.2.1:7000", "[::1]:7000", "localhost:7000"}) {
    p.allow_remote = false;
    p.endpoint = parse_endpoint(loopback);
    EXPECT_NO_THROW(BridgeClient c(p)) << loopback;
  }
  p.token = "";
  EXPECT_THROW_MESSAGE(BridgeClient c(p), InputError, "non-empty shared token");
}

TEST(Protocol, DurationsTokensAndReplies) {
  EXPECT_EQ(ros_duration(1.25), json({{"sec", 1}, {"nanosec", 250000000}}));
  EXPECT_EQ(ros_duration(0.9999999999), json({{"sec", 1}, {"nanosec", 0}}));
  EXPECT_NEAR(ros_duration_seconds(ros_duration(3.141592)), 3.141592, 1e-9);
  EXPECT_TRUE(constant_time_equal("secret", "secret"));
  EXPECT_FALSE(constant_time_equal("secret", "secreT"));
  EXPECT_FALSE(constant_time_equal("secret", "secret2"));
  const json v1 = {{"protocol", kBridgeProtocol}, {"version", kBridgeVersion}};
  auto reply = [&](json r) {
    r.update(v1);
    return r;
  };
  EXPECT_EQ(check_reply(reply({{"type", "ack"}, {"id", "a"}}), "a"), "");
  EXPECT_NE(check_reply({{"type", "ack"}, {"id", "a"}}, "a"), "");  // no protocol, no version
  EXPECT_NE(check_reply(reply({{"type", "ack"}, {"id", "b"}}), "a"), "");
  EXPECT_NE(check_reply(reply({{"type", "status"}, {"id", "a"}, {"state", "maybe"}}), "a"), "");
  EXPECT_EQ(check_reply(reply({{"type", "status"}, {"id", "a"}, {"state", "failed"}, {"message", "slipped"}}), "a"), "");
  EXPECT_NE(check_reply(reply({{"type", "status"}, {"id", "a"}, {"state", "failed"}, {"message", 5}}), "a"), "");
  EXPECT_NE(check_reply({{"type", 3}, {"id", 4}}, "a"), "");
  EXPECT_NE(check_reply(json::array(), "a"), "");
}

TEST(Protocol, RequestIsAJointTrajectoryWithWristPoses) {
  BridgeFixture f;
  const GateTicket t = f.ticket();
  const json r = execute_request(t, "tok");
  EXPECT_EQ(check_execute_request(r), "");
  EXPECT_EQ(r["id"], t.record()["record_hash"]);
  // No table in GRASPS.json: the world's, z = 0.
  EXPECT_EQ(r["wrist_poses"]["header"]["frame_id"], "world");
  EXPECT_FALSE(r.contains("table"));
  const json& jt = r["joint_trajectory"];
  EXPECT_EQ(jt["joint_names"].size(), 15u);
  EXPECT_EQ(jt["points"].size(), t.motion().points.size());
  EXPECT_EQ(jt["points"][0]["time_from_start"], json({{"sec", 0}, {"nanosec", 0}}));
  EXPECT_EQ(jt["points"][0]["positions"].size(), 15u);
  EXPECT_EQ(r["wrist_poses"]["poses"].size(), jt["points"].size());
  EXPECT_NEAR(r["wrist_poses"]["poses"][0]["pose"]["position"]["x"].get<double>(), -0.14, 1e-12);
  json broken = r;
  broken["joint_trajectory"]["points"][1]["positions"].erase(0);
  EXPECT_NE(check_execute_request(broken), "");
  broken = r;
  broken["joint_trajectory"]["points"][1]["time_from_start"] = json({{"sec", 0}, {"nanosec", 0}});
  EXPECT_NE(check_execute_request(broken), "");
}

TEST(Bridge, RoundTripAgainstTheFakeController) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.token = "s3cret";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, "s3cret"));
  const json status = driver.execute(f.ticket());
  EXPECT_EQ(status["state"], "succeeded");
  EXPECT_EQ(status["type"], "status");
  EXPECT_EQ(status["controller"], controller.address());
  EXPECT_TRUE(contains(status["message"].get<std::string>(), "executed"));
  EXPECT_EQ(controller.executed(), 1);
  RecordProperty("ack_round_trip_ms", std::to_string(1e3 * status["ack_s"].get<double>()));
  EXPECT_LT(status["ack_s"].get<double>(), 0.25);
  EXPECT_EQ(status["controller_id"], "fake-controller");
  const auto hellos = controller.hellos();
  ASSERT_EQ(hellos.size(), 1u);
  EXPECT_EQ(hellos[0]["type"], "hello");
  EXPECT_EQ(hellos[0]["token"], "***");
  const auto requests = controller.requests();
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0]["token"], "***");
  EXPECT_EQ(requests[0]["approval"]["operator"], "carol");
  const auto lines = test::read_jsonl(f.log);
  ASSERT_EQ(lines.back()["event"], "execution");
  EXPECT_EQ(lines.back()["driver"], "bridge");
  EXPECT_EQ(lines.back()["controller_id"], "fake-controller");
  EXPECT_EQ(lines.back()["controller_hand"], "five_finger");
  EXPECT_EQ(lines.back()["result"]["state"], "succeeded");
  EXPECT_FALSE(contains(test::read_text(f.log), "s3cret"));  // the token is never logged
}

TEST(Bridge, ControllerReportingFailureIsAnExecutionWithThatState) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.final_state = "aborted";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  EXPECT_EQ(driver.execute(f.ticket())["state"], "aborted");
}

TEST(Bridge, WrongTokenIsRejectedAndNothingMoves) {
  BridgeFixture f;
  FakeController controller;  // expects "fake-token"
  BridgeDriver driver(params_for(controller, "guess"));
  std::string moved;
  const std::string why = failure(driver, f.ticket(), &moved);
  EXPECT_TRUE(contains(why, "refused the hello: wrong token")) << why;
  EXPECT_TRUE(contains(why, "the hand was not moved")) << why;
  EXPECT_EQ(moved, "no");
  EXPECT_EQ(controller.executed(), 0);
  EXPECT_EQ(controller.rejected(), 1);
  const auto lines = test::read_jsonl(f.log);
  EXPECT_EQ(lines.back()["event"], "execution_failed");
  EXPECT_EQ(lines.back()["moved"], "no");
}

TEST(Bridge, GarbageAnswersAreProtocolErrors) {
  BridgeFixture f;
  for (FakeBehaviour b : {FakeBehaviour::kGarbage, FakeBehaviour::kWrongReply}) {
    FakeControllerParams cp;
    cp.behaviour = b;
    FakeController controller(cp);
    BridgeDriver driver(params_for(controller, cp.token));
    const std::string why = failure(driver, f.ticket());
    const char* expected = b == FakeBehaviour::kGarbage ? "not JSON: '<<garbage" : "another request";
    EXPECT_TRUE(contains(why, expected)) << why;
    EXPECT_TRUE(contains(why, "not moved")) << why;
    EXPECT_EQ(controller.executed(), 0);
  }
  EXPECT_EQ(test::count_events(f.log, "execution_failed"), 2);
}

// Issue 19: replies of another protocol or version, and a status whose message is not a string,
// are protocol errors; a controller that echoes the token never gets it printed or logged.
TEST(Bridge, RepliesOfAnotherProtocolOrVersionOrMalformedAreRefused) {
  BridgeFixture f;
  struct Case {
    FakeBehaviour behaviour;
    const char* expected;
  };
  for (const Case& c : {Case{FakeBehaviour::kOtherVersion, "protocol version 2"},
                        Case{FakeBehaviour::kOtherProtocol, "'protocol' is not"},
                        Case{FakeBehaviour::kNumberMessage, "'message' is not a string"}}) {
    FakeControllerParams cp;
    cp.behaviour = c.behaviour;
    FakeController controller(cp);
    BridgeDriver driver(params_for(controller, cp.token));
    const std::string why = failure(driver, f.ticket());
    EXPECT_TRUE(contains(why, c.expected)) << why;
  }
}

TEST(Bridge, AControllerEchoingTheTokenDoesNotGetItPrintedOrLogged) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.behaviour = FakeBehaviour::kEchoToken;
  cp.token = "very-secret-token-42";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  const std::string why = failure(driver, f.ticket());
  EXPECT_TRUE(contains(why, "refused the trajectory")) << why;
  EXPECT_TRUE(contains(why, "***")) << why;
  EXPECT_FALSE(contains(why, cp.token)) << why;
  EXPECT_FALSE(contains(test::read_text(f.log), cp.token));
}

TEST(Bridge, ControllerThatNeverAcknowledgesTimesOut) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.behaviour = FakeBehaviour::kSilent;
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  const auto t0 = std::chrono::steady_clock::now();
  std::string moved;
  const std::string why = failure(driver, f.ticket(), &moved);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(contains(why, "did not acknowledge within 0.25 s")) << why;
  EXPECT_TRUE(contains(why, "the hand was not moved")) << why;
  EXPECT_EQ(moved, "no");
  EXPECT_GE(waited, 0.25);
  EXPECT_LT(waited, 2.0);
  EXPECT_EQ(controller.executed(), 0);
  // The client said cancel before it hung up.
  for (int i = 0; i < 100 && controller.cancels() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(controller.cancels(), 1);
}

TEST(Bridge, AcknowledgedButNoStatusMayHaveMoved) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.behaviour = FakeBehaviour::kAckThenSilent;
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  std::string moved;
  const std::string why = failure(driver, f.ticket(), &moved);
  EXPECT_TRUE(contains(why, "acknowledged but sent no status")) << why;
  EXPECT_EQ(moved, "unknown");
  EXPECT_EQ(test::read_jsonl(f.log).back()["moved"], "unknown");
}

TEST(Bridge, NoControllerListening) {
  BridgeFixture f;
  int port = 0;
  {
    FakeController gone;  // its port is free again once it is gone
    port = gone.port();
  }
  BridgeParams p;
  p.endpoint.port = port;
  p.token = "t";
  BridgeDriver driver(p);
  const std::string why = failure(driver, f.ticket());
  EXPECT_TRUE(contains(why, "cannot connect to the controller")) << why;
}

// --- Issue 19: the controller is bound into the execution check.

TEST(Protocol, HelloAndItsAnswer) {
  const json hello = hello_request("tok");
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["protocol"], kBridgeProtocol);
  EXPECT_EQ(hello["version"], kBridgeVersion);
  EXPECT_EQ(check_hello_request(hello), "");
  EXPECT_NE(check_hello_request(hello_request("")), "");
  json not_hello = hello;
  not_hello["type"] = "execute";
  EXPECT_NE(check_hello_request(not_hello), "");

  const json good = {{"protocol", kBridgeProtocol}, {"version", kBridgeVersion}, {"type", "hello"},
                     {"controller", "lab-hand-2"},  {"hand", "five_finger"}};
  EXPECT_EQ(check_hello_reply(good), "");
  EXPECT_EQ(check_hello_reply({{"protocol", kBridgeProtocol},
                               {"version", kBridgeVersion},
                               {"type", "reject"},
                               {"reason", "wrong token"}}),
            "");
  auto broken = [&](const std::function<void(json&)>& edit) {
    json r = good;
    edit(r);
    return check_hello_reply(r);
  };
  EXPECT_TRUE(contains(broken([](json& r) { r.erase("controller"); }), "'controller'"));
  EXPECT_TRUE(contains(broken([](json& r) { r["controller"] = 7; }), "'controller'"));
  EXPECT_TRUE(contains(broken([](json& r) { r["controller"] = ""; }), "'controller' is empty"));
  EXPECT_TRUE(contains(broken([](json& r) { r["controller"] = "a\nb"; }), "control character"));
  EXPECT_TRUE(contains(broken([](json& r) { r["controller"] = std::string(300, 'x'); }), "300 bytes"));
  EXPECT_TRUE(contains(broken([](json& r) { r.erase("hand"); }), "'hand'"));
  EXPECT_TRUE(contains(broken([](json& r) { r["hand"] = ""; }), "'hand'"));
  EXPECT_TRUE(contains(broken([](json& r) { r["protocol"] = "ros-bridge"; }), "'protocol' is not"));
  EXPECT_TRUE(contains(broken([](json& r) { r["version"] = 2; }), "protocol version 2"));
  EXPECT_TRUE(contains(broken([](json& r) { r.erase("version"); }), "protocol version (none)"));
  EXPECT_TRUE(contains(broken([](json& r) { r["type"] = "ack"; }), "a reply of type 'ack' to the hello"));
  EXPECT_TRUE(contains(broken([](json& r) { r["type"] = "reject"; }), "without a reason"));
  EXPECT_NE(check_hello_reply(json::array()), "");
}

TEST(Bridge, AnApprovalForControllerAExecutesOnA) {
  BridgeFixture f("A");
  EXPECT_EQ(json::parse(test::read_text(f.approval))["controller"], "A");
  FakeControllerParams cp;
  cp.controller_id = "A";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  const json status = driver.execute(f.ticket());
  EXPECT_EQ(status["state"], "succeeded");
  EXPECT_EQ(status["controller_id"], "A");
  EXPECT_EQ(controller.executed(), 1);
  const auto lines = test::read_jsonl(f.log);
  EXPECT_EQ(lines.front()["event"], "approval");
  EXPECT_EQ(lines.front()["controller"], "A");
  EXPECT_EQ(lines.back()["event"], "execution");
  EXPECT_EQ(lines.back()["controller_id"], "A");
  EXPECT_EQ(test::count_events(f.log, "execution_started"), 1);
}

TEST(Bridge, AnApprovalForAIsRefusedOnBWithNothingSentPastTheHello) {
  BridgeFixture f("A");
  FakeControllerParams cp;
  cp.controller_id = "B";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  const Refused r = refusal(driver, f.ticket());
  EXPECT_EQ(r.reason, "controller_mismatch");
  EXPECT_TRUE(contains(r.message, f.approval + ": refused (controller_mismatch)")) << r.message;
  EXPECT_TRUE(contains(r.message, "approved for controller 'A' only")) << r.message;
  EXPECT_TRUE(contains(r.message, "says it is 'B'")) << r.message;
  EXPECT_TRUE(contains(r.message, "the hand was not moved")) << r.message;
  // B answered the hello and then saw the connection close: no execute request, no line at all.
  wait_handled(controller);
  EXPECT_EQ(controller.hellos().size(), 1u);
  EXPECT_TRUE(controller.requests().empty());
  EXPECT_EQ(controller.lines_after_hello(), 0);
  EXPECT_EQ(controller.executed(), 0);
  // A refusal in the audit log, before anything was started, naming the controller the hello gave.
  EXPECT_EQ(test::count_events(f.log, "refusal", "controller_mismatch"), 1);
  EXPECT_EQ(test::count_events(f.log, "execution_started"), 0);
  const json last = test::read_jsonl(f.log).back();
  EXPECT_EQ(last["event"], "refusal");
  EXPECT_EQ(last["stage"], "execute");
  EXPECT_EQ(last["controller_id"], "B");
  EXPECT_EQ(last["controller"], controller.address());
}

TEST(Bridge, AControllerDrivingAnotherHandIsRefused) {
  for (const std::string& approved : {std::string("A"), std::string()}) {
    BridgeFixture f(approved);
    FakeControllerParams cp;
    cp.controller_id = "A";
    cp.hand = "three_finger";
    FakeController controller(cp);
    BridgeDriver driver(params_for(controller, cp.token));
    const Refused r = refusal(driver, f.ticket());
    EXPECT_EQ(r.reason, "hand_mismatch");
    EXPECT_TRUE(contains(r.message, "drives the hand 'three_finger', not 'five_finger'")) << r.message;
    wait_handled(controller);
    EXPECT_TRUE(controller.requests().empty());
    EXPECT_EQ(controller.lines_after_hello(), 0);
    EXPECT_EQ(test::count_events(f.log, "refusal", "hand_mismatch"), 1);
    EXPECT_EQ(test::count_events(f.log, "execution_started"), 0);
  }
}

TEST(Bridge, AnApprovalNamingNoControllerRunsOnAnyOfItsHandAndTheLogSaysWhich) {
  BridgeFixture f;
  EXPECT_FALSE(json::parse(test::read_text(f.approval)).contains("controller"));
  FakeControllerParams cp;
  cp.controller_id = "bench-hand-7";
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  EXPECT_EQ(driver.execute(f.ticket())["state"], "succeeded");
  const auto lines = test::read_jsonl(f.log);
  EXPECT_EQ(lines[lines.size() - 2]["event"], "execution_started");
  EXPECT_EQ(lines[lines.size() - 2]["controller_id"], "bench-hand-7");
  EXPECT_EQ(lines.back()["controller_id"], "bench-hand-7");
}

TEST(Bridge, MalformedHellosAreProtocolErrorsAndNothingMoves) {
  BridgeFixture f("A");
  const json good = {{"protocol", kBridgeProtocol}, {"version", kBridgeVersion}, {"type", "hello"},
                     {"controller", "A"},           {"hand", "five_finger"}};
  struct Case {
    std::function<void(json&)> edit;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {[](json& h) { h.erase("controller"); }, "a hello without a string 'controller'"},
      {[](json& h) { h["protocol"] = "ros-bridge"; }, "'protocol' is not \"gengrasp-bridge\""},
      {[](json& h) { h["version"] = 2; }, "protocol version 2"},
      {[](json& h) { h.erase("hand"); }, "'hand'"},
      {[](json& h) { h["type"] = "ack"; }, "a reply of type 'ack' to the hello"},
  };
  int n = 0;
  for (const Case& c : cases) {
    FakeControllerParams cp;
    cp.hello_reply = good;
    c.edit(*cp.hello_reply);
    FakeController controller(cp);
    BridgeDriver driver(params_for(controller, cp.token));
    std::string moved;
    const std::string why = failure(driver, f.ticket(), &moved);
    EXPECT_TRUE(contains(why, "answered the hello outside the protocol")) << why;
    EXPECT_TRUE(contains(why, c.expected)) << why;
    EXPECT_TRUE(contains(why, "the hand was not moved")) << why;
    EXPECT_EQ(moved, "no");
    wait_handled(controller);
    EXPECT_TRUE(controller.requests().empty()) << why;
    EXPECT_EQ(test::read_jsonl(f.log).back()["event"], "execution_failed");
    EXPECT_EQ(test::read_jsonl(f.log).back()["moved"], "no");
    ++n;
  }
  EXPECT_EQ(test::count_events(f.log, "execution_failed"), n);
  EXPECT_EQ(test::count_events(f.log, "execution_started"), 0);
}

TEST(Bridge, AControllerThatNeverAnswersTheHelloTimesOut) {
  BridgeFixture f;
  FakeControllerParams cp;
  cp.behaviour = FakeBehaviour::kSilentHello;
  FakeController controller(cp);
  BridgeDriver driver(params_for(controller, cp.token));
  std::string moved;
  const std::string why = failure(driver, f.ticket(), &moved);
  EXPECT_TRUE(contains(why, "did not answer the hello within 0.25 s")) << why;
  EXPECT_EQ(moved, "no");
  wait_handled(controller);
  EXPECT_TRUE(controller.requests().empty());
  EXPECT_EQ(test::count_events(f.log, "execution_started"), 0);
}
