// Text anchored at a 3-D point and drawn facing the viewer at a fixed pixel
// height, always on top of the geometry.
#pragma once

#include <Eigen/Core>
#include <string>

#include "render/scene/color.h"

namespace gengrasp::render {

enum class TextAnchor { kLeft, kCenter, kRight };

struct TextLabel {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the owning node's frame
  std::string text;  // printable ASCII; other characters draw as '?'
  Color color = colors::kBlack;
  int pixel_height = 14;  // height of a capital letter, in output pixels
  TextAnchor anchor = TextAnchor::kLeft;
  int offset_x = 4;  // pixels right of the projected anchor
  int offset_y = 4;  // pixels above the projected anchor
  bool halo = true;  // a one-pixel outline in the background colour keeps it readable

  friend bool operator==(const TextLabel& a, const TextLabel& b) {
    return a.position == b.position && a.text == b.text && a.color == b.color &&
           a.pixel_height == b.pixel_height && a.anchor == b.anchor &&
           a.offset_x == b.offset_x && a.offset_y == b.offset_y && a.halo == b.halo;
  }
};

}  // namespace gengrasp::render
