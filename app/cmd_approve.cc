// `gengrasp approve`: an operator's explicit approval of one grasp of a
// GRASPS.json for one view, from the shell (the on-screen review writes the
// same record). See hardware/gate/README.md for the record and the audit log.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/audit_path.h"
#include "app/commands.h"
#include "app/common_flags.h"
#include "app/param_args.h"
#include "hardware/gate/approval.h"
#include "hardware/gate/audit_log.h"

namespace gengrasp::app {
namespace {

struct ApproveArgs {
  std::string grasps;
  int rank = 1;
  std::string view;
  std::string out;
  std::string operator_name;  // default: $USER
  std::string audit_log;      // default: audit.jsonl beside the approval
  std::vector<std::string> timing;  // KEY=VALUE edits of hardware::TrajectoryTiming
  std::string key;             // approval key (default: hardware/gate/approval_key.h)
  std::string controller;      // the bridge controller it may run on (default: any with the hand)
  bool force = false;
  bool json = false;
  bool quiet = false;
};

void run_approve(const ApproveArgs& a) {
  hardware::ApprovalRequest req;
  req.grasps_path = a.grasps;
  req.rank = a.rank;
  req.view_path = a.view;
  req.out_path = a.out;
  req.operator_name = a.operator_name;
  req.key_path = a.key;
  req.overwrite = a.force;
  req.controller = a.controller;
  if (!a.timing.empty()) {
    nlohmann::json t = hardware::timing_to_json(req.timing);
    for (const std::string& s : a.timing) {
      const nlohmann::json edit = assignment_to_json(s);
      for (const auto& [key, value] : edit.items()) {
        if (!t.contains(key)) throw InputError("--timing", "unknown timing key '" + key + "' (keys: " + t.dump() + ")");
        t[key] = value;
      }
    }
    req.timing = hardware::timing_from_json(t, "--timing");
  }
  if (req.operator_name.empty())
    if (const char* user = std::getenv("USER")) req.operator_name = user;
  const hardware::AuditLog log(a.audit_log.empty() ? default_audit_log(a.out) : a.audit_log);
  const nlohmann::json record = hardware::approve_grasp(req, log);
  if (a.json) {
    nlohmann::json j = record;
    j["approval"] = a.out;
    j["audit_log"] = log.path();
    std::cout << j.dump(2) << "\n";
  } else if (!a.quiet) {
    std::cout << "approved rank " << a.rank << " of " << a.grasps << " for view " << a.view << " by "
              << record["operator"].get<std::string>() << " at " << record["approved_at"].get<std::string>() << "\n"
              << "  grasp hash " << record["grasp_hash"].get<std::string>() << ", view hash "
              << record["view"]["hash"].get<std::string>() << ", record hash "
              << record["record_hash"].get<std::string>() << "\n";
    if (record.contains("controller"))
      std::cout << "  only on controller '" << record["controller"].get<std::string>() << "' (execute --bridge)\n";
    std::cout << "  -> " << a.out << " (audit log " << log.path() << ")\n";
  }
  set_exit_code(0);
}

}  // namespace

void register_approve_command(CLI::App& app) {
  auto a = std::make_shared<ApproveArgs>();
  CLI::App* c = app.add_subcommand("approve",
                                   "approve one grasp of a GRASPS.json for one view: writes the approval record that "
                                   "`execute` requires (checks joint limits, velocities and the table first)");
  c->add_option("GRASPS", a->grasps, "GRASPS.json from `gengrasp plan`")->required();
  c->add_option("--rank", a->rank, "the candidate approved, from 1")->capture_default_str();
  c->add_option("--view", a->view, "the view the grasp is approved for (the cloud it was planned on)")->required();
  c->add_option("-o,--out", a->out, "approval record to write (JSON)")->required();
  c->add_option("--operator", a->operator_name, "who approves (default: $USER)");
  c->add_option("--audit-log", a->audit_log, "audit log (JSON lines; default: audit.jsonl beside the approval)");
  c->add_option("--timing", a->timing,
                "KEY=VALUE: how the motion is timed (pregrasp_time, reach_speed, min_reach_time, close_time, "
                "close_hold, sample_period, joint_speed_fraction, default_velocity_limit, reach_style=open|blended, "
                "shape_time); repeatable");
  c->add_option("--key", a->key,
                "approval key that authenticates the record (made on first use, mode 0600; default "
                "$GENGRASP_APPROVAL_KEY, else ~/.config/gengrasp/approval.key)");
  c->add_option("--controller", a->controller,
                "the one bridge controller it may run on (the id its hello gives; default: any controller "
                "driving the hand; an approval bound to a controller does not run in simulation)");
  c->add_flag("--force", a->force, "replace an approval record already at --out");
  add_json_flag(c, a->json, "The approval record");
  add_quiet_flag(c, a->quiet);
  add_package_path_flag(c);
  c->callback([a] { run_approve(*a); });
}

}  // namespace gengrasp::app
