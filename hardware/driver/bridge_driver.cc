#include "hardware/driver/bridge_driver.h"

#include "hardware/bridge/protocol.h"

namespace gengrasp::hardware {

nlohmann::json BridgeDriver::run(const GateTicket& ticket) {
  const nlohmann::json request = execute_request(ticket, token_);
  try {
    nlohmann::json status = client_.exchange(request, ticket.motion().duration);
    status["driver"] = name();
    status["status"] = status["state"];
    status["points"] = request["joint_trajectory"]["points"].size();
    return status;
  } catch (const BridgeError& e) {
    throw DriverError(client_.address(), std::string(e.what()).substr(client_.address().size() + 2),
                      e.accepted() ? "unknown" : "no");
  }
}

nlohmann::json BridgeDriver::summarise(const nlohmann::json& r) const {
  nlohmann::json s = nlohmann::json::object();
  for (const char* key : {"state", "message", "ack_s", "total_s", "points"})
    if (r.contains(key)) s[key] = r[key];
  return s;
}

}  // namespace gengrasp::hardware
