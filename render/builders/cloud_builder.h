// A point cloud as a scene node, its points coloured by height.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "render/scene/node.h"

namespace gengrasp::render {

struct CloudStyle {
  float point_size = 3.0f;       // output pixels
  bool colour_by_height = true;  // colormap() of the height, else `color`
  bool file_colours = true;      // a cloud with rgb/rgba is drawn in its colours (pcl_viewer's default)
  Color color = colors::kGrey;
  // Heights below / above these percentiles take the ends of the colour map,
  // so a few stray points do not flatten the colours of the rest.
  double low_percentile = 0.02;
  double high_percentile = 0.995;
  std::string layer = "cloud";
};

// How to look at a cloud: which world direction is up, and from where.
struct CloudView {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d view_direction{1.0, 0.75, 0.6};  // from the cloud's centre towards the eye
};

// Up is the normal of the dominant plane (the table), facing the sensor, when
// one holds at least a fifth of the points; otherwise -y for a raw capture
// (X_WC = identity: the camera's optical frame, y down) and +z for a
// registered view. The eye is on the sensor's side, somewhat above it.
CloudView natural_view(const PointCloud& cloud);

// Node `name` (at the identity) with the cloud's finite points, coloured by
// their height along `up`.
Node make_cloud_node(const std::vector<Eigen::Vector3f>& p_W, const Eigen::Vector3d& up,
                     const CloudStyle& style = {}, const std::string& name = "cloud");
Node make_cloud_node(const PointCloud& cloud, const CloudStyle& style = {},
                     const std::string& name = "cloud");

}  // namespace gengrasp::render
