#include "hardware/sim/mujoco/trial_world.h"

#include <algorithm>
#include <cmath>

namespace gengrasp::sim {

std::string hand_world_mjcf(const Scene& scene, const ObjectModel& object, const Pose& X_WO, const HandModel& hand,
                            const Pose& X_WH, const HandMjcfOptions& hand_options,
                            const PhysicsOptions& physics, const std::string& model_name,
                            std::vector<std::string>* notes) {
  MjcfParts parts;
  add_table_and_object(scene, object, X_WO, parts);
  add_hand(hand, X_WH, hand_options, parts);
  if (notes) notes->insert(notes->end(), parts.notes.begin(), parts.notes.end());
  return assemble_mjcf(parts, physics, model_name);
}

TrialWorld::TrialWorld(const std::string& xml, const std::string& where, const HandModel& hand, double gravity)
    : w_(xml, where), hand_(hand) {
  object_body_ = w_.body(kObjectBody);
  object_joint_ = w_.joint("object_free");
  table_geom_ = w_.geom(kTableGeom);
  wrist_body_ = w_.body(hand_body_name(hand, hand.wrist_link()));
  wrist_joint_ = w_.joint(hand_body_name(hand, hand.wrist_link()) + "/free");
  mocap_ = w_.m->body_mocapid[w_.body(kHandMocapBody)];
  link_of_body_.assign(w_.m->nbody, -1);
  for (int l = 0; l < hand.num_links(); ++l) {
    body_of_link_.push_back(w_.body(hand_body_name(hand, l)));
    link_of_body_[body_of_link_.back()] = l;
  }
  joint_id_.assign(hand.num_joints(), -1);
  for (int j = 0; j < hand.num_joints(); ++j)
    if (hand.joint(j).moves()) joint_id_[j] = w_.joint(hand_joint_name(hand, j));
  for (int d = 0; d < hand.num_dof(); ++d) actuator_.push_back(w_.actuator(hand_actuator_name(hand, d)));
  // The arm carries the hand: its weight is compensated at each link's centre of mass.
  for (int b = 0; b < w_.m->nbody; ++b)
    if (link_of_body_[b] >= 0) w_.d->xfrc_applied[6 * b + 2] = w_.m->body_mass[b] * gravity;
}

void TrialWorld::place(const Pose& X_WH, const Eigen::VectorXd& q, const Pose& X_WO) {
  w_.set_free_pose(wrist_joint_, X_WH);
  w_.set_free_pose(object_joint_, X_WO);
  for (int j = 0; j < hand_.num_joints(); ++j) {
    const HandJoint& J = hand_.joint(j);
    if (joint_id_[j] < 0 || J.q_source < 0) continue;
    w_.d->qpos[w_.m->jnt_qposadr[joint_id_[j]]] = J.q_multiplier * q[J.q_source] + J.q_offset;
    w_.d->qvel[w_.m->jnt_dofadr[joint_id_[j]]] = 0;
  }
  command(X_WH, q);
  mj_forward(w_.m, w_.d);
}

void TrialWorld::command(const Pose& X_WH, const Eigen::VectorXd& q) {
  const Eigen::Vector3d p = X_WH.translation();
  Eigen::Quaterniond r(X_WH.rotation());
  r.normalize();
  mjtNum* mp = w_.d->mocap_pos + 3 * mocap_;
  mjtNum* mq = w_.d->mocap_quat + 4 * mocap_;
  mp[0] = p.x(), mp[1] = p.y(), mp[2] = p.z();
  mq[0] = r.w(), mq[1] = r.x(), mq[2] = r.y(), mq[3] = r.z();
  for (int d = 0; d < hand_.num_dof(); ++d) w_.d->ctrl[actuator_[d]] = q[d];
}

void TrialWorld::push(const Eigen::Vector3d& f) {
  for (int k = 0; k < 3; ++k) w_.d->xfrc_applied[6 * object_body_ + k] = f[k];
}

Eigen::VectorXd TrialWorld::measured_q() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(hand_.num_dof());
  for (int d = 0; d < hand_.num_dof(); ++d) {
    const int j = hand_.dof_joints()[d];
    const HandJoint& J = hand_.joint(j);
    const double value = w_.d->qpos[w_.m->jnt_qposadr[joint_id_[j]]];
    q[d] = J.q_multiplier != 0.0 ? (value - J.q_offset) / J.q_multiplier : value;
  }
  return q;
}

std::vector<double> TrialWorld::object_normal_forces() const {
  std::vector<double> force(static_cast<size_t>(hand_.num_links()), 0.0);
  for (const LinkForce& c : object_contact_forces()) force[static_cast<size_t>(c.link)] += c.normal;
  return force;
}

TrialSnapshot TrialWorld::snapshot(const std::string& moment) const {
  TrialSnapshot s;
  s.moment = moment;
  s.time = time();
  s.X_WH = wrist_pose();
  s.X_WO = object_pose();
  s.hand_object_contacts = contacts().object_points;
  for (int l = 0; l < hand_.num_links(); ++l) s.links.emplace_back(hand_.link(l).name, w_.body_pose(body_of_link_[l]));
  return s;
}

TrialWorld::Contacts TrialWorld::contacts() const {
  Contacts c;
  for (int i = 0; i < w_.d->ncon; ++i) {
    const mjContact& k = w_.d->contact[i];
    const int b1 = w_.m->geom_bodyid[k.geom1], b2 = w_.m->geom_bodyid[k.geom2];
    const int l1 = link_of_body_[b1], l2 = link_of_body_[b2];
    if ((l1 < 0) == (l2 < 0)) continue;  // not hand against something else
    const int link = l1 >= 0 ? l1 : l2;
    const int other_body = l1 >= 0 ? b2 : b1;
    const int other_geom = l1 >= 0 ? k.geom2 : k.geom1;
    if (other_body == object_body_) {
      c.object_links.insert(link);
      ++c.object_points;
    } else if (other_geom == table_geom_) {
      c.hand_table = true;
    }
    c.deepest = std::max(c.deepest, -k.dist);
  }
  return c;
}

std::vector<TrialWorld::LinkForce> TrialWorld::object_contact_forces() const {
  // mj_contactForce gives the force in the contact frame (rows of `frame`, the first the normal
  // from geom1 to geom2), the force on geom2.
  std::vector<LinkForce> out;
  for (int i = 0; i < w_.d->ncon; ++i) {
    const mjContact& k = w_.d->contact[i];
    const int b1 = w_.m->geom_bodyid[k.geom1], b2 = w_.m->geom_bodyid[k.geom2];
    const int link = b2 == object_body_ ? link_of_body_[b1] : b1 == object_body_ ? link_of_body_[b2] : -1;
    if (link < 0) continue;
    mjtNum f[6];
    mj_contactForce(w_.m, w_.d, i, f);
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) f_W += f[r] * Eigen::Vector3d(k.frame[3 * r], k.frame[3 * r + 1], k.frame[3 * r + 2]);
    out.push_back({link, {Eigen::Vector3d(k.pos[0], k.pos[1], k.pos[2]), b2 == object_body_ ? f_W : -f_W}, std::abs(f[0])});
  }
  return out;
}

}  // namespace gengrasp::sim
