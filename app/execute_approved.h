// An approved grasp carried out after the approval gate's checks: on the MuJoCo
// simulation (a scene) or a controller over the TCP bridge. `gengrasp execute`
// and `view candidates`' x key both run it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "hardware/bridge/bridge_client.h"

namespace gengrasp::app {

struct ExecuteTarget {
  std::string sim_scene;  // --sim SCENE
  std::string bridge;     // --bridge HOST:PORT
  std::string audit_log;  // default: audit.jsonl beside the approval
  std::string token;      // default: $GENGRASP_BRIDGE_TOKEN
  bool allow_remote = false;
  hardware::BridgeParams timeouts;  // connect, ack and status timeouts
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool no_pushes = false;
  std::string key;  // approval key (default: hardware/gate/approval_key.h)
};

struct ExecuteResult {
  std::string driver;   // "sim" or "bridge"
  nlohmann::json result;  // the driver's outcome
  bool done = false;    // it lifted (sim) or the controller succeeded (bridge)
};

// The gate's checks on `approval` for `view`, then the driver. Throws InputError (a GateRefusal
// among them) naming what is wrong; every refusal is in the audit log.
ExecuteResult execute_approved(const std::string& approval, const std::string& view, const ExecuteTarget& target);

// The outcome in a line or two, as `gengrasp execute` prints it.
std::string describe_execution(const ExecuteResult& r);

}  // namespace gengrasp::app
