#include "hardware/bridge/protocol.h"

#include <cmath>

#include "hardware/gate/approval.h"

namespace gengrasp::hardware {
using nlohmann::json;

namespace {

json ros_pose(const Pose& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return {{"position", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
          {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}

json vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

bool numbers(const json& a, size_t n) {
  if (!a.is_array() || a.size() != n) return false;
  for (const json& v : a)
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
  return true;
}

bool is_duration(const json& d) {
  return d.is_object() && d.contains("sec") && d["sec"].is_number_integer() && d.contains("nanosec") &&
         d["nanosec"].is_number_integer() && d["nanosec"].get<long long>() >= 0 &&
         d["nanosec"].get<long long>() < 1000000000LL;
}

}  // namespace

json ros_duration(double seconds) {
  long long sec = static_cast<long long>(std::floor(seconds));
  long long ns = std::llround((seconds - static_cast<double>(sec)) * 1e9);
  if (ns >= 1000000000LL) ++sec, ns -= 1000000000LL;
  return {{"sec", sec}, {"nanosec", ns}};
}

double ros_duration_seconds(const json& d) {
  return static_cast<double>(d["sec"].get<long long>()) + 1e-9 * static_cast<double>(d["nanosec"].get<long long>());
}

json hello_request(const std::string& token) {
  return {{"protocol", kBridgeProtocol}, {"version", kBridgeVersion}, {"type", "hello"}, {"token", token}};
}

json execute_request(const GateTicket& ticket, const std::string& token) {
  const HandModel& hand = ticket.hand();
  // The poses are in the frame of the view the grasp was planned on: the world of a simulated
  // scene (table top z = 0) or, where the view's table is known, that view's frame.
  const std::string frame = ticket.safety_table() ? "view" : "world";
  json points = json::array();
  json poses = json::array();
  for (const TimedPoint& p : ticket.motion().points) {
    points.push_back(
        {{"positions", vector_json(p.q)}, {"velocities", vector_json(p.qd)}, {"time_from_start", ros_duration(p.t)}});
    poses.push_back({{"pose", ros_pose(p.X_WH)}, {"time_from_start", ros_duration(p.t)}});
  }
  const json& r = ticket.record();
  json request = {
      {"protocol", kBridgeProtocol},
      {"version", kBridgeVersion},
      {"type", "execute"},
      {"id", r.value("record_hash", std::string())},
      {"token", token},
      {"hand", hand.name()},
      {"approval",
       {{"operator", r.value("operator", std::string())},
        {"approved_at", r.value("approved_at", std::string())},
        {"rank", r.value("rank", 0)},
        {"grasp_hash", r.value("grasp_hash", std::string())},
        {"record_hash", r.value("record_hash", std::string())}}},
      {"duration_s", ticket.motion().duration},
      {"joint_trajectory",
       {{"header", {{"frame_id", frame}}}, {"joint_names", hand.dof_names()}, {"points", points}}},
      {"wrist_poses",
       {{"header", {{"frame_id", frame}}}, {"child_frame_id", hand.link(hand.wrist_link()).name}, {"poses", poses}}}};
  // The table the gate checked the motion against, in the poses' frame (issue 17): a controller
  // given a camera-frame plan knows where the table is without assuming z = 0.
  if (ticket.safety_table()) {
    const Eigen::Vector4d& t = *ticket.safety_table();
    request["table"] = {{"plane", {t[0], t[1], t[2], t[3]}}};
  }
  return request;
}

// "" when `m` is an object of this protocol and version whose type is `type`; `message` and
// `kind` name it in what is wrong ("the request", "an execute request").
static std::string check_request_header(const json& m, const char* type, const std::string& message,
                                        const std::string& kind) {
  if (!m.is_object()) return message + " is not a JSON object";
  if (m.value("protocol", std::string()) != kBridgeProtocol) return "not the gengrasp-bridge protocol";
  if (!m.contains("version") || m["version"] != kBridgeVersion) return "protocol version other than 1";
  if (m.value("type", std::string()) != type) return "not " + kind;
  return "";
}

static std::string check_execute_request_unguarded(const json& m) {
  if (const std::string header = check_request_header(m, "execute", "the request", "an execute request");
      !header.empty())
    return header;
  for (const char* key : {"id", "token", "hand"})
    if (!m.contains(key) || !m[key].is_string() || m[key].get<std::string>().empty())
      return std::string("'") + key + "' is missing";
  const json jt = m.value("joint_trajectory", json());
  if (!jt.is_object() || !jt.contains("joint_names") || !jt["joint_names"].is_array() || !jt.contains("points") ||
      !jt["points"].is_array() || jt["points"].empty())
    return "'joint_trajectory' needs joint_names and points";
  const size_t n = jt["joint_names"].size();
  double last = -1.0;
  for (const json& p : jt["points"]) {
    if (!p.is_object() || !numbers(p.value("positions", json()), n) || !numbers(p.value("velocities", json()), n))
      return "a point's positions or velocities do not match joint_names";
    if (!is_duration(p.value("time_from_start", json()))) return "a point's time_from_start is not {sec, nanosec}";
    const double t = ros_duration_seconds(p["time_from_start"]);
    if (t < last || (last >= 0 && t == last)) return "time_from_start does not increase";
    last = t;
  }
  const json wp = m.value("wrist_poses", json());
  if (!wp.is_object() || !wp.contains("poses") || !wp["poses"].is_array() || wp["poses"].size() != jt["points"].size())
    return "'wrist_poses' needs one pose per point";
  return "";
}

// "" when `r` is an object with a string 'type' that names this protocol and version.
static std::string check_reply_header(const json& r) {
  if (!r.is_object() || !r.contains("type") || !r["type"].is_string()) return "not a reply object with a 'type'";
  // Every reply names the protocol and version it speaks: a controller of another protocol, or
  // of a version this client does not know, is not trusted to have understood the request.
  if (!r.contains("protocol") || r["protocol"] != kBridgeProtocol)
    return std::string("a reply whose 'protocol' is not \"") + kBridgeProtocol + "\"";
  if (!r.contains("version") || !r["version"].is_number_integer() || r["version"].get<long long>() != kBridgeVersion)
    return "a reply of protocol version " + (r.contains("version") ? r["version"].dump() : std::string("(none)")) +
           " (this client speaks " + std::to_string(kBridgeVersion) + ")";
  return "";
}

static std::string check_hello_request_unguarded(const json& m) {
  if (const std::string header = check_request_header(m, "hello", "the hello", "a hello"); !header.empty())
    return header;
  if (!m.contains("token") || !m["token"].is_string() || m["token"].get<std::string>().empty())
    return "'token' is missing";
  return "";
}

static std::string check_hello_reply_unguarded(const json& r) {
  if (const std::string header = check_reply_header(r); !header.empty()) return header;
  const std::string type = r["type"].get<std::string>();
  if (type == "reject") return r.contains("reason") && r["reason"].is_string() ? "" : "a reject without a reason";
  if (type != "hello") return "a reply of type '" + type + "' to the hello (a hello or a reject expected)";
  if (!r.contains("controller") || !r["controller"].is_string()) return "a hello without a string 'controller'";
  if (const std::string why = controller_id_problem(r["controller"].get<std::string>()); !why.empty())
    return "a hello whose 'controller' " + why;
  if (!r.contains("hand") || !r["hand"].is_string() || r["hand"].get<std::string>().empty())
    return "a hello without a non-empty string 'hand'";
  return "";
}

static std::string check_reply_unguarded(const json& r, const std::string& id) {
  if (const std::string header = check_reply_header(r); !header.empty()) return header;
  if (r.value("id", std::string()) != id)
    return "a reply for another request (id " + r.value("id", std::string("?")) + ")";
  const std::string type = r["type"].get<std::string>();
  if (type == "ack") return "";
  if (type == "reject") return r.contains("reason") && r["reason"].is_string() ? "" : "a reject without a reason";
  if (type == "status") {
    if (!r.contains("state") || !r["state"].is_string()) return "a status without a string 'state'";
    if (r.contains("message") && !r["message"].is_string()) return "a status whose 'message' is not a string";
    const std::string s = r["state"].get<std::string>();
    return s == "succeeded" || s == "failed" || s == "aborted"
               ? ""
               : "a status whose state is not succeeded, failed or aborted";
  }
  return "an unknown reply type '" + type + "'";
}

std::string check_execute_request(const json& request) {
  try {
    return check_execute_request_unguarded(request);
  } catch (const json::exception& e) {
    return std::string("malformed request: ") + e.what();
  }
}

std::string check_hello_request(const json& hello) {
  try {
    return check_hello_request_unguarded(hello);
  } catch (const json::exception& e) {
    return std::string("malformed hello: ") + e.what();
  }
}

std::string check_hello_reply(const json& reply) {
  try {
    return check_hello_reply_unguarded(reply);
  } catch (const json::exception& e) {
    return std::string("malformed reply: ") + e.what();
  }
}

std::string check_reply(const json& reply, const std::string& id) {
  try {
    return check_reply_unguarded(reply, id);
  } catch (const json::exception& e) {
    return std::string("malformed reply: ") + e.what();
  }
}

}  // namespace gengrasp::hardware
