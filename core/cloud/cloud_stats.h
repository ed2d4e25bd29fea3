// Summary statistics of a cloud and the sanity check of its units.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "core/cloud/point_cloud.h"

namespace gengrasp {

struct CloudStats {
  std::size_t points = 0;             // all points, NaN included
  std::size_t finite = 0;             // points with three finite coordinates
  Eigen::Vector3d min = Eigen::Vector3d::Zero();       // bounds of the finite points
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the finite points
  Eigen::Vector3d extent() const { return finite ? Eigen::Vector3d(max - min) : Eigen::Vector3d::Zero(); }
};

CloudStats compute_stats(const PointCloud& cloud);

struct UnitsCheckParams {
  // Robust extent (2nd to 98th percentile, largest axis) above which a cloud
  // "clearly" is not in metres: a tabletop scene in millimetres spans hundreds
  // or thousands of "metres", a real room under 20 m.
  double error_extent = 50.0;  // metres
  double warn_extent = 20.0;   // metres: suspicious, reported as a warning
};

enum class UnitsVerdict { kOk, kSuspicious, kNotMetres };

struct UnitsCheck {
  UnitsVerdict verdict = UnitsVerdict::kOk;
  double robust_extent = 0.0;  // metres (if the cloud were in metres)
  std::string message;         // empty when kOk; names the unit scale option otherwise
};

// Checks that the cloud's finite points look like metres. The message of a
// failing check says what was found and to set the unit scale (0.001 for mm;
// on the command line --scale).
UnitsCheck check_units(const PointCloud& cloud, const UnitsCheckParams& params = {});

// The fraction of the finite points in front of the camera X_WC (positive depth
// along its z axis, the optical axis of PCD's VIEWPOINT); 0 for no finite point.
// A VIEWPOINT that puts every point behind the camera is almost always wrong
// (another frame, or the inverse pose), and orients every normal the wrong way.
double fraction_in_front_of_camera(const PointCloud& cloud);

}  // namespace gengrasp
