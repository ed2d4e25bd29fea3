// Internal to hardware/sim: the MuJoCo world of a hand, the table and one
// object, with the hand's handles in it. The wrist follows a mocap body
// through a weld, the actuated joints follow position actuators, and the
// hand's weight is compensated at every link (the arm carries it). Used by the
// trial (grasp_trial.h) and by closing a taught hand in physics
// (physics_close.h). Include only from .cc files: it includes MuJoCo.
#pragma once

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

#include "core/common/pose.h"
#include "core/common/trial_record.h"
#include "core/hand/hand_model.h"
#include "hardware/sim/mujoco/hand_mjcf.h"
#include "hardware/sim/mujoco/mjcf.h"
#include "hardware/sim/mujoco/mujoco_handle.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"

namespace gengrasp::sim {

// The MJCF of the table, the object at X_WO and the hand with its wrist at
// X_WH (joints at zero). What the writers changed or noticed (balanced
// inertias) is appended to `notes`.
std::string hand_world_mjcf(const Scene& scene, const ObjectModel& object, const Pose& X_WO, const HandModel& hand,
                            const Pose& X_WH, const HandMjcfOptions& hand_options,
                            const PhysicsOptions& physics, const std::string& model_name,
                            std::vector<std::string>* notes);

class TrialWorld {
 public:
  // Compiles `xml` (hand_world_mjcf); `where` names the input in messages.
  // `gravity` [m/s^2] is the world's, for the compensation of the hand's weight.
  TrialWorld(const std::string& xml, const std::string& where, const HandModel& hand, double gravity);

  MjHandle& mj() { return w_; }
  double dt() const { return w_.m->opt.timestep; }
  double time() const { return w_.d->time; }

  // Puts hand, fingers (q, size hand.num_dof()) and object at rest where given,
  // commands them to stay there.
  void place(const Pose& X_WH, const Eigen::VectorXd& q, const Pose& X_WO);
  // Targets: the wrist's mocap pose and the actuated joints' positions (q, size hand.num_dof()).
  void command(const Pose& X_WH, const Eigen::VectorXd& q);
  void step() { mj_step(w_.m, w_.d); }
  // A constant force [N] on the object's centre of mass (zero: none).
  void push(const Eigen::Vector3d& f);

  Pose object_pose() const { return w_.body_pose(object_body_); }
  Pose wrist_pose() const { return w_.body_pose(wrist_body_); }

  // The actuated joints' measured values as a dof vector (size hand.num_dof()):
  // the inverse of place's mapping joint = q_multiplier * q[q_source] + q_offset,
  // read at each dof's own joint. Not clamped (MuJoCo's limits are soft).
  Eigen::VectorXd measured_q() const;

  // Normal force [N] the object presses on each hand link with (size
  // hand.num_links(); summed over contact points, mj_contactForce's first
  // component; 0 for links not touching it).
  std::vector<double> object_normal_forces() const;

  // The hand-object contacts now: the hand link, the point and the force the hand applies
  // to the object there (world frame, N), and its normal component's size.
  struct LinkForce {
    int link = -1;
    ContactForce force;
    double normal = 0.0;  // |normal component| [N]
  };
  std::vector<LinkForce> object_contact_forces() const;

  // Every link's pose in the world, with the object's, at this moment.
  TrialSnapshot snapshot(const std::string& moment) const;

  struct Contacts {
    std::set<int> object_links;  // hand links touching the object
    int object_points = 0;       // hand-object contact points
    bool hand_table = false;
    double deepest = 0.0;        // largest hand-object / hand-table penetration
  };
  Contacts contacts() const;

 private:
  MjHandle w_;
  const HandModel& hand_;
  int object_body_ = -1, object_joint_ = -1, table_geom_ = -1, wrist_body_ = -1, wrist_joint_ = -1, mocap_ = -1;
  std::vector<int> link_of_body_, body_of_link_, joint_id_, actuator_;
};

}  // namespace gengrasp::sim
