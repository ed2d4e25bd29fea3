// An arrow from tail to head: a cylinder shaft and a cone head. Flattening
// turns it into a triangle mesh.
#pragma once

#include <Eigen/Core>

#include "render/scene/color.h"

namespace gengrasp::render {

struct Arrow {
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();  // in the owning node's frame
  Eigen::Vector3d head = Eigen::Vector3d::UnitZ();
  Color color = colors::kOrange;
  float opacity = 1.0f;
  // Shaft radius in metres; 0: 4% of the length.
  double shaft_radius = 0.0;
  // Head length and radius as multiples of the shaft radius.
  double head_length_ratio = 6.0;
  double head_radius_ratio = 2.2;

  friend bool operator==(const Arrow& a, const Arrow& b) {
    return a.tail == b.tail && a.head == b.head && a.color == b.color && a.opacity == b.opacity &&
           a.shaft_radius == b.shaft_radius && a.head_length_ratio == b.head_length_ratio &&
           a.head_radius_ratio == b.head_radius_ratio;
  }
};

}  // namespace gengrasp::render
