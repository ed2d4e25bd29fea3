#include "app/review_window.h"

#include <cstdlib>
#include <iostream>

#include "app/audit_path.h"
#include "core/common/error.h"
#include "hardware/gate/audit_log.h"

namespace gengrasp::app {

render::Approver gate_approver(hardware::ApprovalRequest base, std::string audit_log, nlohmann::json* record_out) {
  if (base.operator_name.empty())
    if (const char* user = std::getenv("USER")) base.operator_name = user;
  if (audit_log.empty()) audit_log = default_audit_log(base.out_path);
  return [base, audit_log, record_out](int rank) -> render::ApprovalOutcome {
    hardware::ApprovalRequest req = base;
    req.rank = rank;
    const hardware::AuditLog log(audit_log);
    try {
      *record_out = hardware::approve_grasp(req, log);
      (*record_out)["audit_log_path"] = log.path();
      return {true, "approved rank " + std::to_string(rank) + " -> " + req.out_path};
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      return {false, e.what()};
    }
  };
}

void show_review(render::Viewer& viewer, const render::CandidateReview& review) {
  render::Picture pic = review.picture();
  pic.scene.hidden_layers = viewer.scene().hidden_layers;
  viewer.set_scene(pic.scene);
  viewer.set_legend(pic.legend);
  viewer.set_status(review.status());
}

void attach_review(render::Viewer& viewer, render::CandidateReview& review) {
  viewer.set_status(review.status());
  viewer.set_extra_help(render::CandidateReview::keys());
  viewer.set_key_handler([&review](const render::KeyEvent& e, render::Viewer& v) {
    const render::KeyAction a = review.handle(e);
    if (a != render::KeyAction::kIgnored) show_review(v, review);
    return a;
  });
  viewer.set_tick_handler([&review](double dt, render::Viewer& v) {
    if (!review.tick(dt)) return false;
    show_review(v, review);
    return true;
  });
}

}  // namespace gengrasp::app
