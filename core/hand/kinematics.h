// Forward kinematics of a HandModel into a preallocated per-thread workspace.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/common/pose.h"
#include "core/hand/hand_model.h"

namespace gengrasp {

// Per-thread data for one hand pose; make it once with make_workspace and reuse it.
struct HandWorkspace {
  std::vector<Pose> X_WL;              // every link's pose in the world (size num_links)
  std::vector<double> joint_position;  // every joint's value, mimics resolved (size num_joints)
};

HandWorkspace make_workspace(const HandModel& model);

// Pose of a joint's child link in its parent link for joint value `value`:
// X_PL = X_PJ * X_JL(value), a rotation about (revolute, continuous) or translation along
// (prismatic) the joint axis; X_PJ for fixed joints.
Pose joint_transform(const HandJoint& joint, double value);

// Every link's pose in the world for wrist pose X_WH and actuated joint values q
// (size num_dof, [rad] or [m]); mimic joints follow their joint. Allocates nothing.
void forward_kinematics(const HandModel& model, const Pose& X_WH, const Eigen::VectorXd& q,
                        HandWorkspace& ws);

// The joints (indices into HandModel::joints(), in kinematic order) whose child links
// are `links` or their ancestors: what forward_kinematics_of needs to place those links.
std::vector<int> joints_placing(const HandModel& model, const std::vector<int>& links);

// forward_kinematics for the listed joints only (from joints_placing): the poses of
// their child links and of the wrist are set, the other links' are left as they were.
void forward_kinematics_of(const HandModel& model, const std::vector<int>& joints, const Pose& X_WH,
                           const Eigen::VectorXd& q, HandWorkspace& ws);

// The wrist pose that puts link `link` at X_WL for joint values q: X_WH = X_WL * X_HL^-1
// (method.md, generation step 3: a link pose sampled from a query density gives the wrist).
// Uses ws as scratch (its link poses are for the wrist at the identity afterwards).
Pose wrist_pose_for_link(const HandModel& model, int link, const Pose& X_WL,
                         const Eigen::VectorXd& q, HandWorkspace& ws);

// World-frame bounds of the hand's geometry for the pose in ws (after forward_kinematics):
// collision shapes, and visual shapes too when `include_visual`. Exact for every shape type.
Eigen::AlignedBox3d hand_bounds(const HandModel& model, const HandWorkspace& ws,
                                bool include_visual = true);

}  // namespace gengrasp
