// `gengrasp execute`: an approved grasp carried out by a hand driver, the
// MuJoCo simulation (--sim SCENE) or a real controller over the TCP bridge
// (--bridge HOST:PORT), after the approval gate (hardware/gate/gate.h).
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/audit_path.h"
#include "app/commands.h"
#include "app/common_flags.h"
#include "core/common/error.h"
#include "hardware/bridge/bridge_client.h"
#include "hardware/driver/bridge_driver.h"
#include "hardware/driver/sim_driver.h"
#include "hardware/gate/gate.h"

namespace gengrasp::app {
namespace {

struct ExecuteArgs {
  std::string approval;
  std::string view;
  std::string sim_scene;
  std::string bridge;
  std::string audit_log;  // default: audit.jsonl beside the approval
  std::string token;      // default: $GENGRASP_BRIDGE_TOKEN
  bool allow_remote = false;
  hardware::BridgeParams timeouts;  // connect, ack and status timeouts
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool no_pushes = false;
  std::string key;  // approval key (default: hardware/gate/approval_key.h)
  bool json = false;
  bool quiet = false;  // accepted as by every command: the outcome is the result, printed either way
};

// The driver, its inputs checked before the gate looks at the approval.
std::unique_ptr<hardware::HandDriver> make_driver(const ExecuteArgs& a) {
  if (!a.sim_scene.empty()) {
    hardware::SimDriverParams p;
    if (a.seed_given) p.seed = a.seed;
    p.pushes = !a.no_pushes;
    return std::make_unique<hardware::SimDriver>(a.sim_scene, p);
  }
  hardware::BridgeParams p = a.timeouts;
  p.endpoint = hardware::parse_endpoint(a.bridge);
  p.allow_remote = a.allow_remote;
  p.token = hardware::bridge_token(a.token);
  return std::make_unique<hardware::BridgeDriver>(p);
}

void print_sim(const nlohmann::json& o) {
  std::printf("simulated trial (%s, seed %llu): lift %s (object rose %.3f m), robust %s\n",
              o["scene"].get<std::string>().c_str(), static_cast<unsigned long long>(o["seed"].get<std::uint64_t>()),
              o["lift_success"].get<bool>() ? "SUCCESS" : "failure", o["object_rise_m"].get<double>(),
              o.value("robustness", std::string()) == "not tested" ? "not tested (--no-pushes)"
              : o["robust_success"].get<bool>()                    ? "SUCCESS"
                                                                   : "failure");
  std::string links;
  for (const auto& l : o["links_in_contact"]) links += (links.empty() ? "" : ", ") + l.get<std::string>();
  std::printf("  links in contact: %s; hand touched the table: %s; wrist error %.4f m\n",
              links.empty() ? "none" : links.c_str(), o["hand_table_contact"].get<bool>() ? "yes" : "no",
              o["wrist_error_m"].get<double>());
}

void print_bridge(const nlohmann::json& s) {
  std::printf("controller %s ('%s'): %s (%s); acknowledged in %.1f ms, done in %.3f s, %zu points sent\n",
              s["controller"].get<std::string>().c_str(), s.value("controller_id", std::string()).c_str(),
              s["state"].get<std::string>().c_str(),
              s.value("message", std::string()).c_str(), 1e3 * s["ack_s"].get<double>(), s["total_s"].get<double>(),
              s["points"].get<std::size_t>());
}

void run_execute(const ExecuteArgs& a) {
  if (a.sim_scene.empty() == a.bridge.empty())
    throw InputError("execute", "give exactly one of --sim SCENE and --bridge HOST:PORT");
  hardware::GateParams gp;
  gp.key_path = a.key;
  const hardware::Gate gate(hardware::AuditLog(a.audit_log.empty() ? default_audit_log(a.approval) : a.audit_log), gp);
  const std::string driver_name = a.sim_scene.empty() ? "bridge" : "sim";
  std::unique_ptr<hardware::HandDriver> driver;
  try {
    driver = make_driver(a);
  } catch (const InputError& e) {
    gate.log_refusal(a.approval, driver_name, "bad_input", e.what());
    throw;
  }
  hardware::GateTicket ticket = gate.check(a.approval, a.view, driver->name());
  const nlohmann::json result = driver->execute(std::move(ticket));
  if (a.json) {
    std::cout << result.dump(2) << "\n";
  } else if (driver_name == "sim") {
    print_sim(result);
  } else {
    print_bridge(result);
  }
  // A grasp that did not lift, or a controller that reports a failure, is not the gate's or the
  // input's fault: exit 1.
  const bool done = driver_name == "bridge" ? result.value("state", std::string()) == "succeeded"
                                            : result.value("lift_success", false);
  set_exit_code(done ? 0 : 1);
}

}  // namespace

void register_execute_command(CLI::App& app) {
  auto a = std::make_shared<ExecuteArgs>();
  CLI::App* c =
      app.add_subcommand("execute",
                         "carry out an approved grasp in simulation (--sim) or on a controller over the TCP bridge "
                         "(--bridge), after the approval gate's checks");
  c->add_option("--approval", a->approval, "approval record from `gengrasp approve`")->required();
  c->add_option("--view", a->view, "the view seen now: must be the approved view")->required();
  auto* sim = c->add_option("--sim", a->sim_scene, "run the MuJoCo trial in this scene (JSON)");
  auto* bridge = c->add_option("--bridge", a->bridge, "controller address HOST:PORT (or PORT: 127.0.0.1)");
  sim->excludes(bridge);
  c->add_option("--audit-log", a->audit_log, "audit log (JSON lines; default: audit.jsonl beside the approval)");
  c->add_option("--key", a->key, "approval key the record must verify with (default: as `approve`)");
  c->add_option("--token", a->token, std::string("bridge token (default: $") + hardware::kBridgeTokenEnv + ")");
  c->add_flag("--allow-remote", a->allow_remote, "let --bridge connect to an address that is not loopback");
  c->add_option("--connect-timeout", a->timeouts.connect_timeout_s, "s to connect to the controller")
      ->capture_default_str();
  c->add_option("--ack-timeout", a->timeouts.ack_timeout_s,
                "s for the controller's answer to the hello, and to the trajectory")
      ->capture_default_str();
  c->add_option("--status-timeout", a->timeouts.status_timeout_s, "s past the motion's duration for its status")
      ->capture_default_str();
  c->add_option("--seed", a->seed, "simulated trial seed (default: the scene's)")->each([a](const std::string&) {
    a->seed_given = true;
  });
  c->add_flag("--no-pushes", a->no_pushes, "simulation: skip the six pushes (lift success only)");
  add_json_flag(c, a->json, "The outcome");
  add_quiet_flag(c, a->quiet);
  c->callback([a] { run_execute(*a); });
}

}  // namespace gengrasp::app
