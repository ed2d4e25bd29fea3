// Points drawn as screen-space squares, with per-point colour and size.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/scene/color.h"

namespace gengrasp::render {

struct PointSet {
  std::vector<Eigen::Vector3f> positions;  // p_NP, in the owning node's frame
  std::vector<Color> colors;  // one per point, or empty: every point has `color`
  std::vector<float> sizes;   // pixels, one per point, or empty: every point has `size`
  Color color = colors::kGrey;
  float size = 4.0f;     // pixels (of the output image)
  float opacity = 1.0f;  // in [0, 1]

  const Color& color_of(std::size_t i) const { return colors.empty() ? color : colors[i]; }
  float size_of(std::size_t i) const { return sizes.empty() ? size : sizes[i]; }

  friend bool operator==(const PointSet& a, const PointSet& b) {
    return a.positions == b.positions && a.colors == b.colors && a.sizes == b.sizes &&
           a.color == b.color && a.size == b.size && a.opacity == b.opacity;
  }
};

}  // namespace gengrasp::render
