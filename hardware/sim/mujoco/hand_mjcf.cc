#include "hardware/sim/mujoco/hand_mjcf.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "core/hand/kinematics.h"

namespace gengrasp::sim {
namespace {

// Collision groups: hand geoms (contype 2) touch the object and the table
// (conaffinity 1), never each other.
constexpr const char* kHandCollision = "contype=\"2\" conaffinity=\"1\"";

std::string pose_attributes(const Pose& X) {
  return "pos=\"" + mjcf_vec(X.translation()) + "\" quat=\"" + mjcf_quat(X) + "\"";
}

void add_geoms(const HandModel& hand, int link, const HandMjcfOptions& o, std::ostringstream& body,
               std::ostringstream& asset) {
  const HandLink& L = hand.link(link);
  const double fr[3] = {o.friction, 0.02, 0.0001};
  for (size_t i = 0; i < L.collision.size(); ++i) {
    const Shape& s = L.collision[i];
    const std::string name = hand_body_name(hand, link) + "/geom" + std::to_string(i);
    std::ostringstream g;
    g << "<geom name=\"" << name << "\" " << pose_attributes(s.X_LS) << " " << kHandCollision
      << " friction=\"" << mjcf_numbers(fr, 3) << "\" rgba=\"0.7 0.7 0.75 1\"";
    switch (s.type) {
      case ShapeType::kBox:
        g << " type=\"box\" size=\"" << mjcf_vec(0.5 * s.box_size) << "\"";
        break;
      case ShapeType::kCylinder: {
        const double size[2] = {s.radius, 0.5 * s.length};
        g << " type=\"cylinder\" size=\"" << mjcf_numbers(size, 2) << "\"";
        break;
      }
      case ShapeType::kSphere:
        g << " type=\"sphere\" size=\"" << mjcf_numbers(&s.radius, 1) << "\"";
        break;
      case ShapeType::kMesh: {
        if (!s.mesh) continue;  // missing file: nothing to collide with
        asset << "<mesh name=\"" << name << "\" vertex=\"";
        const auto& v = s.mesh->mesh().vertices;
        for (size_t k = 0; k < v.size(); ++k) asset << (k ? " " : "") << mjcf_vec(v[k]);
        asset << "\"/>\n";
        g << " type=\"mesh\" mesh=\"" << name << "\"";
        break;
      }
    }
    g << "/>\n";
    body << g.str();
  }
}

void add_inertial(const HandLink& L, const HandMjcfOptions& o, std::ostringstream& body,
                  std::vector<std::string>& notes) {
  const Inertial& I = L.inertial;
  const double mass = std::max(I.mass, o.min_mass);
  Eigen::Matrix3d J = I.inertia * (I.mass > 0 ? mass / I.mass : 1.0);
  if (J.diagonal().maxCoeff() <= 0) J = Eigen::Matrix3d::Identity() * (mass * 1e-4);  // a 1 cm ball's order
  // Real URDFs carry inertias that break A + B >= C (the Allegro's link_1.0);
  // MuJoCo refuses them unless told to balance them, which the compiler is.
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();  // ascending
  if (e[0] + e[1] < e[2] * (1.0 - 1e-9))
    notes.push_back("link '" + L.name + "': inertia breaks the triangle inequality; MuJoCo balanced it");
  // MJCF takes a full inertia only without an orientation: express it in the link frame.
  const Eigen::Matrix3d R = I.X_LI.rotation();
  J = R * J * R.transpose();
  const double full[6] = {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};
  body << "<inertial pos=\"" << mjcf_vec(I.X_LI.translation()) << "\" mass=\"" << mjcf_numbers(&mass, 1)
       << "\" fullinertia=\"" << mjcf_numbers(full, 6) << "\"/>\n";
}

// The subtree of `link` (its body, joint, geoms and children), recursively.
void add_link(const HandModel& hand, int link, const HandMjcfOptions& o, const Pose& X_parent_link,
              std::ostringstream& body, std::ostringstream& asset, std::vector<std::string>& notes) {
  body << "<body name=\"" << hand_body_name(hand, link) << "\" " << pose_attributes(X_parent_link) << ">\n";
  const HandLink& L = hand.link(link);
  const int pj = L.parent_joint;
  if (pj >= 0) {
    const HandJoint& j = hand.joint(pj);
    if (j.moves()) {
      const double effort = j.effort > 0 ? j.effort : o.default_effort;
      const double kp = effort / o.position_gain_rad;
      const double damping = o.damping_ratio * 2.0 * std::sqrt(kp * o.armature);
      body << "<joint name=\"" << hand_joint_name(hand, pj) << "\" type=\""
           << (j.type == JointType::kPrismatic ? "slide" : "hinge") << "\" axis=\"" << mjcf_vec(j.axis)
           << "\" armature=\"" << mjcf_numbers(&o.armature, 1) << "\" damping=\"" << mjcf_numbers(&damping, 1)
           << "\"";
      if (j.type != JointType::kContinuous) {
        const double range[2] = {j.lower, j.upper};
        body << " limited=\"true\" range=\"" << mjcf_numbers(range, 2) << "\"";
      }
      body << "/>\n";
    }
  } else {
    body << "<freejoint name=\"" << hand_body_name(hand, link) << "/free\"/>\n";
  }
  add_inertial(L, o, body, notes);
  add_geoms(hand, link, o, body, asset);
  for (int c : L.children) add_link(hand, c, o, hand.joint(hand.link(c).parent_joint).X_PJ, body, asset, notes);
  body << "</body>\n";
}

}  // namespace

std::string hand_body_name(const HandModel& hand, int link) { return "hand/" + hand.link(link).name; }
std::string hand_joint_name(const HandModel& hand, int joint) { return "hand/" + hand.joint(joint).name; }
std::string hand_actuator_name(const HandModel& hand, int dof) {
  return "hand/act/" + hand.joint(hand.dof_joints()[dof]).name;
}

void add_hand(const HandModel& hand, const Pose& X_WH, const HandMjcfOptions& o, MjcfParts& parts) {
  std::ostringstream body, asset, equality, actuator;
  body << "<body name=\"" << kHandMocapBody << "\" mocap=\"true\" " << pose_attributes(X_WH) << "/>\n";
  add_link(hand, hand.wrist_link(), o, X_WH, body, asset, parts.notes);
  equality << "<weld name=\"hand/wrist_weld\" body1=\"" << kHandMocapBody << "\" body2=\""
           << hand_body_name(hand, hand.wrist_link()) << "\" solref=\"" << mjcf_numbers(&o.weld_timeconst, 1)
           << " 1\"/>\n";
  for (int ji = 0; ji < hand.num_joints(); ++ji) {
    const HandJoint& j = hand.joint(ji);
    if (!j.moves() || j.dof >= 0 || j.q_source < 0) continue;
    // Mimic: joint = multiplier * source + offset.
    const int source = hand.dof_joints()[j.q_source];
    const double poly[5] = {j.q_offset, j.q_multiplier, 0, 0, 0};
    equality << "<joint name=\"hand/mimic/" << j.name << "\" joint1=\"" << hand_joint_name(hand, ji)
             << "\" joint2=\"" << hand_joint_name(hand, source) << "\" polycoef=\"" << mjcf_numbers(poly, 5)
             << "\"/>\n";
  }
  for (int d = 0; d < hand.num_dof(); ++d) {
    const int ji = hand.dof_joints()[d];
    const HandJoint& j = hand.joint(ji);
    const double effort = j.effort > 0 ? j.effort : o.default_effort;
    const double kp = effort / o.position_gain_rad;
    const double force[2] = {-effort, effort};
    actuator << "<position name=\"" << hand_actuator_name(hand, d) << "\" joint=\"" << hand_joint_name(hand, ji)
             << "\" kp=\"" << mjcf_numbers(&kp, 1) << "\" forcelimited=\"true\" forcerange=\""
             << mjcf_numbers(force, 2) << "\"";
    if (j.type != JointType::kContinuous) {
      const double range[2] = {j.lower, j.upper};
      actuator << " ctrllimited=\"true\" ctrlrange=\"" << mjcf_numbers(range, 2) << "\"";
    }
    actuator << "/>\n";
  }
  parts.asset += asset.str();
  parts.worldbody += body.str();
  parts.equality += equality.str();
  parts.actuator += actuator.str();
}

}  // namespace gengrasp::sim
