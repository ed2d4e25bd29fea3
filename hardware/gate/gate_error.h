// Why the gate refused: an InputError (the program exits 2) that carries a
// short machine-readable reason beside its message, for the audit log.
//
// Reasons: bad_record (not a complete approval record, a field missing or of the
// wrong type), unknown_version (another format or version), tampered (the
// record's hash does not match its fields: edited by hand), unapproved (the
// grasp to move is not the one approved: GRASPS.json gone or changed), stale_view
// (the view given is not the approved one), hand_changed (the hand's URDF is not
// the one planned for), joint_limit, velocity_limit, table_collision (safety.h),
// scene_mismatch (execute --sim: the view is not of the scene given),
// controller_mismatch (the bridge's controller is not the one approved, or the
// simulation runs an approval bound to a controller), hand_mismatch (the
// controller drives another hand), bad_input (a file or option the approval or
// execution needs is wrong).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/common/error.h"
#include "hardware/gate/audit_log.h"

namespace gengrasp::hardware {

class GateRefusal : public InputError {
 public:
  // Message: "FILE: refused (REASON): WHAT".
  GateRefusal(std::string reason, const std::string& file, const std::string& what)
      : InputError(file, "refused (" + reason + "): " + what), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// Appends a "refusal" line (`fields` plus reason and message) to `log`. A
// refusal stands whether or not it can be logged: when the log cannot be
// written this throws InputError with `message` and why it was not logged.
void log_refusal(const AuditLog& log, nlohmann::json fields, const std::string& reason, const std::string& message);

}  // namespace gengrasp::hardware
