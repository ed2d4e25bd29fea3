// Line segments of a fixed pixel width, with per-segment colour.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "render/scene/color.h"

namespace gengrasp::render {

struct LineSet {
  std::vector<Eigen::Vector3f> points;                  // in the owning node's frame
  std::vector<std::array<std::uint32_t, 2>> segments;  // indices into points
  std::vector<Color> colors;  // one per segment, or empty: every segment has `color`
  Color color = colors::kBlack;
  float width = 1.5f;  // pixels (of the output image)
  float opacity = 1.0f;

  const Color& color_of(std::size_t i) const { return colors.empty() ? color : colors[i]; }

  // Adds the segment a-b (two new points) with an optional colour of its own.
  void add_segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b);
  void add_segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Color& c);
  // Adds a polyline through `p` (closed: back to the first point).
  void add_polyline(const std::vector<Eigen::Vector3f>& p, bool closed = false);

  friend bool operator==(const LineSet& a, const LineSet& b) {
    return a.points == b.points && a.segments == b.segments && a.colors == b.colors &&
           a.color == b.color && a.width == b.width && a.opacity == b.opacity;
  }
};

}  // namespace gengrasp::render
