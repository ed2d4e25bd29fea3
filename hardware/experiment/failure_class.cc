#include "hardware/experiment/failure_class.h"

namespace gengrasp::sim {

const std::vector<std::string>& failure_classes() {
  static const std::vector<std::string> k{"simulation unstable", "moved during the reach", "hand hit the table", "closed on nothing",
                                          "slipped on the lift",    "dropped in the pushes", "tipped over",
                                          "other"};
  return k;
}

std::string failure_class(const TrialOutcome& o, const FailureThresholds& t) {
  if (o.unstable) return "simulation unstable";  // before anything else: nothing after the blow-up is real
  if (o.robust_success) return "";
  if (!o.lift_success) {
    if (o.reach_displacement_m > t.reach_displacement_m || o.reach_rotation_deg > t.reach_rotation_deg)
      return "moved during the reach";
    if (o.hand_table_contact) return "hand hit the table";
    if (o.closed_contact_links == 0) return "closed on nothing";
    if (o.links_in_contact.empty()) return "slipped on the lift";
    if (o.tipped_over) return "tipped over";  // still touching, turned over instead of lifted
    return "other";  // still touching after the hold, but not risen 10 cm (pinned, dragged)
  }
  return "dropped in the pushes";
}

}  // namespace gengrasp::sim
