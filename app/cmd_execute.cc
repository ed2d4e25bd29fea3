// `gengrasp execute`: an approved grasp carried out by a hand driver, the
// MuJoCo simulation (--sim SCENE) or a real controller over the TCP bridge
// (--bridge HOST:PORT), after the approval gate (hardware/gate/gate.h).
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/common_flags.h"
#include "core/common/error.h"
#include "app/execute_approved.h"

namespace gengrasp::app {
namespace {

struct ExecuteArgs {
  std::string approval;
  std::string view;
  ExecuteTarget target;
  bool json = false;
  bool quiet = false;  // accepted as by every command: the outcome is the result, printed either way
};

void run_execute(const ExecuteArgs& a) {
  const ExecuteResult r = execute_approved(a.approval, a.view, a.target);
  if (a.json)
    std::cout << r.result.dump(2) << "\n";
  else
    std::cout << describe_execution(r);
  // A grasp that did not lift, or a controller that reports a failure, is not the gate's or the
  // input's fault: exit 1.
  set_exit_code(r.done ? 0 : 1);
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
  auto* sim = c->add_option("--sim", a->target.sim_scene, "run the MuJoCo trial in this scene (JSON)");
  auto* bridge = c->add_option("--bridge", a->target.bridge, "controller address HOST:PORT (or PORT: 127.0.0.1)");
  sim->excludes(bridge);
  c->add_option("--audit-log", a->target.audit_log, "audit log (JSON lines; default: audit.jsonl beside the approval)");
  c->add_option("--key", a->target.key, "approval key the record must verify with (default: as `approve`)");
  c->add_option("--token", a->target.token, std::string("bridge token (default: $") + hardware::kBridgeTokenEnv + ")");
  c->add_flag("--allow-remote", a->target.allow_remote, "let --bridge connect to an address that is not loopback");
  c->add_option("--connect-timeout", a->target.timeouts.connect_timeout_s, "s to connect to the controller")
      ->capture_default_str();
  c->add_option("--ack-timeout", a->target.timeouts.ack_timeout_s,
                "s for the controller's answer to the hello, and to the trajectory")
      ->capture_default_str();
  c->add_option("--status-timeout", a->target.timeouts.status_timeout_s, "s past the motion's duration for its status")
      ->capture_default_str();
  c->add_option("--seed", a->target.seed, "simulated trial seed (default: the scene's)")->each([a](const std::string&) {
    a->target.seed_given = true;
  });
  c->add_flag("--no-pushes", a->target.no_pushes, "simulation: skip the six pushes (lift success only)");
  add_json_flag(c, a->json, "The outcome");
  add_quiet_flag(c, a->quiet);
  add_package_path_flag(c);
  c->callback([a] { run_execute(*a); });
}

}  // namespace gengrasp::app
