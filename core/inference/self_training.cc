#include "core/inference/self_training.h"

#include "core/common/check.h"


#include "core/common/atomic_file.h"

namespace gengrasp {

namespace {

Waypoint waypoint_of(const TrajectoryPoint& t, const HandModel& hand) {
  Waypoint w;
  w.X_WH = t.X_WH;
  GENGRASP_CHECK_ARGUMENT_SIZE(t.q.size(), hand.num_dof(), "a trajectory point's q");
  for (int d = 0; d < hand.num_dof(); ++d) w.joints[hand.dof_names()[static_cast<size_t>(d)]] = t.q[d];
  return w;
}

}  // namespace

Demonstration demonstration_from_grasp(const RankedGrasp& grasp, const HandModel& hand,
                                       const SelfDemonstrationSource& source) {
  Demonstration d;
  d.name = source.name;
  d.folder = source.folder;
  d.hand_urdf = hand.source_path();
  d.hand_hash = file_hash(hand.source_path());
  d.wrist_link = hand.link(hand.wrist_link()).name;
  d.object_name = source.object_name;
  for (const TrajectoryPoint& t : grasp.trajectory)
    if (t.label == "pregrasp") d.trajectory.push_back(waypoint_of(t, hand));
  TrajectoryPoint at_grasp{"grasp", grasp.X_WH, grasp.q};
  d.trajectory.push_back(waypoint_of(at_grasp, hand));
  GENGRASP_CHECK(d.trajectory.size() == 2, "a planned grasp has one pre-grasp waypoint");
  d.approach_index = 0;
  d.views.push_back({source.view_path, source.X_WC});
  return d;
}

}  // namespace gengrasp
