// The bridge protocol (hardware/bridge/README.md): JSON lines over TCP.
//   client -> controller: {"type": "hello", "token"}  first, on every connection
//   controller -> client: {"type": "hello", "controller": ID, "hand": NAME} or {"type": "reject", "reason"}
//   client -> controller: {"type": "execute", ...}  the approved trajectory, with the shared token
//   controller -> client: {"type": "ack"} or {"type": "reject", "reason"}
//   controller -> client: {"type": "status", "state": "succeeded" | "failed" | "aborted"}
//   client -> controller: {"type": "cancel"} when it gives up waiting (best effort)
// The joint part is shaped like ROS trajectory_msgs/JointTrajectory (joint_names,
// points with positions, velocities and time_from_start {sec, nanosec}); the
// wrist poses like geometry_msgs/Pose, one per point.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hardware/gate/gate.h"

namespace gengrasp::hardware {

inline constexpr const char* kBridgeProtocol = "gengrasp-bridge";
inline constexpr int kBridgeVersion = 1;

// builtin_interfaces/Duration: {"sec": s, "nanosec": ns}.
nlohmann::json ros_duration(double seconds);
double ros_duration_seconds(const nlohmann::json& duration);

// The hello the client opens every connection with: who are you, and which hand do you drive?
nlohmann::json hello_request(const std::string& token);

// "" when `hello` is a well-formed hello (protocol, version, type, a non-empty token); otherwise
// what is wrong. For controllers.
std::string check_hello_request(const nlohmann::json& hello);

// A controller's answer to the hello: {"type": "hello", "controller": ID, "hand": NAME} (ID
// as approval.h's controller_id_problem allows, NAME non-empty) or {"type": "reject", "reason"}.
// "" when well formed; otherwise what is wrong.
std::string check_hello_reply(const nlohmann::json& reply);

// The execute request for a gate-checked grasp; `id` is the approval's record hash.
nlohmann::json execute_request(const GateTicket& ticket, const std::string& token);

// "" when `request` is a well-formed execute request (protocol, version,
// type, id, token, joint trajectory with consistent sizes and increasing
// times, one wrist pose per point); otherwise what is wrong. For controllers.
std::string check_execute_request(const nlohmann::json& request);

// Tokens are compared with constant_time_equal (core/common/constant_time.h).

// A controller's reply to request `id`: {"type": "ack"|"reject"|"status", ...}.
// "" when well formed; otherwise what is wrong.
std::string check_reply(const nlohmann::json& reply, const std::string& id);

}  // namespace gengrasp::hardware
