// Rigid poses. Convention: X_AB is frame B expressed in frame A, so
// X_WO = X_WH * X_HO. Quaternions are written (w, x, y, z) in files.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace gengrasp {

using Pose = Eigen::Isometry3d;

// A pose from position and quaternion (w, x, y, z); the quaternion is normalised.
Pose make_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
Pose make_pose(double x, double y, double z, double qw, double qx, double qy, double qz);

// Position and (w, x, y, z) quaternion with w >= 0.
std::array<double, 7> pose_to_array(const Pose& X);

// Parses "x,y,z,qw,qx,qy,qz" (or "x,y,z" for identity rotation). Throws
// InputError naming `what` when malformed, non-finite or a zero quaternion.
Pose parse_pose(const std::string& text, const std::string& what);

// True when X is a rigid transform: orthonormal rotation with det +1, finite.
bool is_rigid(const Eigen::Matrix4d& X, double tolerance = 1e-6);

// Camera pose looking from `from` to `at`, camera z forward, x right, y down
// (the optical-frame convention of depth cameras), with world +z as "up".
Pose look_at(const Eigen::Vector3d& from, const Eigen::Vector3d& at,
             const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace gengrasp
