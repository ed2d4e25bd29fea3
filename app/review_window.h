// The operator's review of candidates in a window (render/viewer/candidate_review.h) as the app
// wires it: the approval gate behind the confirmation, and the window kept in step with the
// review. `view candidates` and `demo` (where there is a display) use it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hardware/gate/approval.h"
#include "render/viewer/candidate_review.h"
#include "render/viewer/viewer.h"

namespace gengrasp::app {

// Confirming (a, then y) runs the gate for `base` with the rank confirmed: its checks first,
// the record written (into *record_out, with "audit_log_path"), and only then "approved"; a
// refusal is shown in the window, printed on stderr and in the audit log (`audit_log`; empty:
// beside the approval). The operator is $USER when base names none.
render::Approver gate_approver(hardware::ApprovalRequest base, std::string audit_log, nlohmann::json* record_out);

// Shows the review's current candidate, keeping the layers the operator hid.
void show_review(render::Viewer& viewer, const render::CandidateReview& review);

// The review's keys and its motion's clock on the viewer.
void attach_review(render::Viewer& viewer, render::CandidateReview& review);

}  // namespace gengrasp::app
