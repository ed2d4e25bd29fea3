#include "app/execute_approved.h"

#include <cstdio>
#include <memory>

#include "app/audit_path.h"
#include "core/common/error.h"
#include "hardware/driver/bridge_driver.h"
#include "hardware/driver/sim_driver.h"
#include "hardware/gate/gate.h"

namespace gengrasp::app {
namespace {

// The driver, its inputs checked before the gate looks at the approval.
std::unique_ptr<hardware::HandDriver> make_driver(const ExecuteTarget& a) {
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

std::string describe_sim(const nlohmann::json& o) {
  char line[512];
  std::snprintf(line, sizeof line, "simulated trial (%s, seed %llu): lift %s (object rose %.3f m), robust %s\n",
                o["scene"].get<std::string>().c_str(), static_cast<unsigned long long>(o["seed"].get<std::uint64_t>()),
                o["lift_success"].get<bool>() ? "SUCCESS" : "failure", o["object_rise_m"].get<double>(),
                o.value("robustness", std::string()) == "not tested" ? "not tested (--no-pushes)"
                : o["robust_success"].get<bool>()                    ? "SUCCESS"
                                                                     : "failure");
  std::string text = line;
  std::string links;
  for (const auto& l : o["links_in_contact"]) links += (links.empty() ? "" : ", ") + l.get<std::string>();
  std::snprintf(line, sizeof line, "  links in contact: %s; hand touched the table: %s; wrist error %.4f m\n",
                links.empty() ? "none" : links.c_str(), o["hand_table_contact"].get<bool>() ? "yes" : "no",
                o["wrist_error_m"].get<double>());
  return text + line;
}

std::string describe_bridge(const nlohmann::json& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "controller %s ('%s'): %s (%s); acknowledged in %.1f ms, done in %.3f s, %zu points sent\n",
                s["controller"].get<std::string>().c_str(), s.value("controller_id", std::string()).c_str(),
                s["state"].get<std::string>().c_str(), s.value("message", std::string()).c_str(),
                1e3 * s["ack_s"].get<double>(), s["total_s"].get<double>(), s["points"].get<std::size_t>());
  return line;
}

}  // namespace

ExecuteResult execute_approved(const std::string& approval, const std::string& view, const ExecuteTarget& a) {
  if (a.sim_scene.empty() == a.bridge.empty())
    throw InputError("execute", "give exactly one of --sim SCENE and --bridge HOST:PORT");
  hardware::GateParams gp;
  gp.key_path = a.key;
  const hardware::Gate gate(hardware::AuditLog(a.audit_log.empty() ? default_audit_log(approval) : a.audit_log), gp);
  ExecuteResult r;
  r.driver = a.sim_scene.empty() ? "bridge" : "sim";
  std::unique_ptr<hardware::HandDriver> driver;
  try {
    driver = make_driver(a);
  } catch (const InputError& e) {
    gate.log_refusal(approval, r.driver, "bad_input", e.what());
    throw;
  }
  hardware::GateTicket ticket = gate.check(approval, view, driver->name());
  r.result = driver->execute(std::move(ticket));
  r.done = r.driver == "bridge" ? r.result.value("state", std::string()) == "succeeded"
                                : r.result.value("lift_success", false);
  return r;
}

std::string describe_execution(const ExecuteResult& r) {
  return r.driver == "sim" ? describe_sim(r.result) : describe_bridge(r.result);
}

}  // namespace gengrasp::app
