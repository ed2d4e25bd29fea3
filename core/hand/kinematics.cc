#include "core/hand/kinematics.h"

#include "core/common/check.h"

#include <cmath>

namespace gengrasp {

HandWorkspace make_workspace(const HandModel& model) {
  HandWorkspace ws;
  ws.X_WL.assign(model.num_links(), Pose::Identity());
  ws.joint_position.assign(model.num_joints(), 0.0);
  return ws;
}

Pose joint_transform(const HandJoint& joint, double value) {
  Pose X_PL = joint.X_PJ;
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      X_PL.linear() = joint.X_PJ.linear() * Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      X_PL.translation() += joint.X_PJ.linear() * (value * joint.axis);
      break;
    case JointType::kFixed: break;
  }
  return X_PL;
}

namespace {

// Whether R is exactly the identity (most URDF joint origins have no rotation).
inline bool is_identity(const Eigen::Matrix3d& R) {
  return R(0, 0) == 1 && R(1, 1) == 1 && R(2, 2) == 1 && R(0, 1) == 0 && R(0, 2) == 0 && R(1, 0) == 0 &&
         R(1, 2) == 0 && R(2, 0) == 0 && R(2, 1) == 0;
}

// R_WL = R_WJ * AngleAxis(value, axis) for an axis along +-x, +-y or +-z,
// written out: the same operations, on the non-zero entries only, as the
// general product (the rotation's diagonal entry on the axis is (1 - c) + c, as
// AngleAxis computes it). Returns false for another axis.
inline bool rotate_about_unit_axis(const Eigen::Matrix3d& R_WJ, const Eigen::Vector3d& axis, double value,
                                   Eigen::Matrix3d& R_WL) {
  int k = -1;
  for (int i = 0; i < 3; ++i) {
    const double a = axis[i], b = axis[(i + 1) % 3], c = axis[(i + 2) % 3];
    if ((a == 1 || a == -1) && b == 0 && c == 0) k = i;
  }
  if (k < 0) return false;
  const double s = std::sin(value) * axis[k], c = std::cos(value), one = (1.0 - c) * (axis[k] * axis[k]) + c;
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // rotation in the (i, j) plane
  R_WL.col(k) = R_WJ.col(k) * one;
  R_WL.col(i) = R_WJ.col(i) * c + R_WJ.col(j) * s;
  R_WL.col(j) = R_WJ.col(i) * -s + R_WJ.col(j) * c;
  return true;
}

}  // namespace

namespace {

// X_WL of joint j's child from its parent's pose.
inline void place_child(const HandJoint& joint, const Eigen::VectorXd& q, std::size_t j, HandWorkspace& ws) {
  const double value = joint.q_source >= 0 ? joint.q_multiplier * q[joint.q_source] + joint.q_offset : 0.0;
  ws.joint_position[j] = value;
  const Pose& X_WP = ws.X_WL[joint.parent_link];
  Pose& X_WL = ws.X_WL[joint.child_link];
  // X_WL = X_WP * X_PJ * X_JL, written out to keep it to two 3x3 products
  // (fewer for joint origins without rotation and axes along x, y or z).
  const Eigen::Matrix3d R_WJ = is_identity(joint.X_PJ.linear()) ? Eigen::Matrix3d(X_WP.linear())
                                                                 : Eigen::Matrix3d(X_WP.linear() * joint.X_PJ.linear());
  const Eigen::Vector3d p_WJ = X_WP.linear() * joint.X_PJ.translation() + X_WP.translation();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous: {
      Eigen::Matrix3d R_WL;
      if (!rotate_about_unit_axis(R_WJ, joint.axis, value, R_WL))
        R_WL = R_WJ * Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      X_WL.linear() = R_WL;
      X_WL.translation() = p_WJ;
      break;
    }
    case JointType::kPrismatic:
      X_WL.linear() = R_WJ;
      X_WL.translation() = p_WJ + R_WJ * (value * joint.axis);
      break;
    case JointType::kFixed:
      X_WL.linear() = R_WJ;
      X_WL.translation() = p_WJ;
      break;
  }
}

}  // namespace

void forward_kinematics(const HandModel& model, const Pose& X_WH, const Eigen::VectorXd& q,
                        HandWorkspace& ws) {
  GENGRASP_CHECK_ARGUMENT_SIZE(q.size(), model.num_dof(), "forward_kinematics: q");
  GENGRASP_CHECK_ARGUMENT_SIZE(ws.X_WL.size(), model.num_links(), "forward_kinematics: the workspace's link poses");
  GENGRASP_CHECK_ARGUMENT_SIZE(ws.joint_position.size(), model.num_joints(), "forward_kinematics: the workspace's joints");
  ws.X_WL[0] = X_WH;
  const std::vector<HandJoint>& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) place_child(joints[j], q, j, ws);
}

std::vector<int> joints_placing(const HandModel& model, const std::vector<int>& links) {
  std::vector<bool> needed(static_cast<std::size_t>(model.num_links()), false);
  for (int l : links) needed[static_cast<std::size_t>(l)] = true;
  const std::vector<HandJoint>& joints = model.joints();
  // Joints are in kinematic order (parents first), so one backward pass marks every ancestor.
  for (std::size_t j = joints.size(); j-- > 0;)
    if (needed[static_cast<std::size_t>(joints[j].child_link)]) needed[static_cast<std::size_t>(joints[j].parent_link)] = true;
  std::vector<int> out;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (needed[static_cast<std::size_t>(joints[j].child_link)]) out.push_back(static_cast<int>(j));
  return out;
}

void forward_kinematics_of(const HandModel& model, const std::vector<int>& joint_list, const Pose& X_WH,
                           const Eigen::VectorXd& q, HandWorkspace& ws) {
  GENGRASP_CHECK_ARGUMENT_SIZE(q.size(), model.num_dof(), "forward_kinematics_of: q");
  GENGRASP_CHECK_ARGUMENT_SIZE(ws.X_WL.size(), model.num_links(), "forward_kinematics_of: the workspace's link poses");
  ws.X_WL[0] = X_WH;
  const std::vector<HandJoint>& joints = model.joints();
  for (int j : joint_list) place_child(joints[static_cast<std::size_t>(j)], q, static_cast<std::size_t>(j), ws);
}

Pose wrist_pose_for_link(const HandModel& model, int link, const Pose& X_WL,
                         const Eigen::VectorXd& q, HandWorkspace& ws) {
  GENGRASP_CHECK(link >= 0 && link < model.num_links(), "wrist_pose_for_link: no such link");
  forward_kinematics(model, Pose::Identity(), q, ws);
  const Pose& X_HL = ws.X_WL[link];
  return X_WL * X_HL.inverse(Eigen::Isometry);
}

namespace {

void extend_by_shape(const Shape& s, const Pose& X_WL, Eigen::AlignedBox3d& box) {
  const Pose X_WS = X_WL * s.X_LS;
  const Eigen::Vector3d c = X_WS.translation();
  switch (s.type) {
    case ShapeType::kSphere:
      box.extend(c - Eigen::Vector3d::Constant(s.radius));
      box.extend(c + Eigen::Vector3d::Constant(s.radius));
      break;
    case ShapeType::kCylinder: {
      // Per axis: |a_i| h + r sqrt(1 - a_i^2), a the unit axis in the world.
      const Eigen::Vector3d a = X_WS.linear().col(2);
      const Eigen::Vector3d e =
          a.cwiseAbs() * (0.5 * s.length) +
          s.radius * (Eigen::Vector3d::Ones() - a.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      box.extend(c - e);
      box.extend(c + e);
      break;
    }
    case ShapeType::kBox: {
      const Eigen::Vector3d e = X_WS.linear().cwiseAbs() * (0.5 * s.box_size);
      box.extend(c - e);
      box.extend(c + e);
      break;
    }
    case ShapeType::kMesh:
      if (s.mesh)
        for (const Eigen::Vector3d& v : s.mesh->mesh().vertices) box.extend(X_WS * v);
      break;
  }
}

}  // namespace

Eigen::AlignedBox3d hand_bounds(const HandModel& model, const HandWorkspace& ws,
                                bool include_visual) {
  Eigen::AlignedBox3d box;
  for (int l = 0; l < model.num_links(); ++l) {
    for (const Shape& s : model.link(l).collision) extend_by_shape(s, ws.X_WL[l], box);
    if (include_visual)
      for (const Shape& s : model.link(l).visual) extend_by_shape(s, ws.X_WL[l], box);
  }
  return box;
}

}  // namespace gengrasp
