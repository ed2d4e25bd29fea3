// The owning node's frame drawn as three arrows: x red, y green, z blue.
#pragma once

#include "render/scene/color.h"

namespace gengrasp::render {

struct CoordinateFrame {
  double axis_length = 0.1;  // metres
  double shaft_radius = 0.0;  // metres; 0: 4% of axis_length
  float opacity = 1.0f;

  friend bool operator==(const CoordinateFrame& a, const CoordinateFrame& b) {
    return a.axis_length == b.axis_length && a.shaft_radius == b.shaft_radius &&
           a.opacity == b.opacity;
  }
};

}  // namespace gengrasp::render
