#include "core/common/pose.h"

#include <cmath>
#include <vector>

#include "core/common/error.h"
#include "core/common/number_list.h"

namespace gengrasp {

Pose make_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = p;
  return X;
}

Pose make_pose(double x, double y, double z, double qw, double qx, double qy, double qz) {
  return make_pose(Eigen::Vector3d(x, y, z), Eigen::Quaterniond(qw, qx, qy, qz));
}

std::array<double, 7> pose_to_array(const Pose& X) {
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::Vector3d p = X.translation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

Pose parse_pose(const std::string& text, const std::string& what) {
  const std::vector<double> v = parse_number_list(text, what);
  if (v.size() != 3 && v.size() != 7)
    throw InputError(what, "expected x,y,z or x,y,z,qw,qx,qy,qz, got " + std::to_string(v.size()) +
                               " values");
  if (v.size() == 3) return make_pose(v[0], v[1], v[2], 1, 0, 0, 0);
  const double n = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (n < 1e-9) throw InputError(what, "zero quaternion in '" + text + "'");
  return make_pose(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
}

bool is_rigid(const Eigen::Matrix4d& X, double tolerance) {
  if (!X.allFinite()) return false;
  const Eigen::Matrix3d R = X.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > tolerance)
    return false;
  if (std::abs(R.determinant() - 1.0) > tolerance) return false;
  const Eigen::RowVector4d last = X.row(3);
  return (last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() <= tolerance;
}

Pose look_at(const Eigen::Vector3d& from, const Eigen::Vector3d& at, const Eigen::Vector3d& up) {
  Eigen::Vector3d z = (at - from).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitY());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Pose X = Pose::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = from;
  return X;
}

}  // namespace gengrasp
