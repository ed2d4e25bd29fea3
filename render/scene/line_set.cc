#include "render/scene/line_set.h"

namespace gengrasp::render {

void LineSet::add_segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const auto i = static_cast<std::uint32_t>(points.size());
  points.push_back(a);
  points.push_back(b);
  segments.push_back({i, i + 1});
  if (!colors.empty()) colors.push_back(color);
}

void LineSet::add_segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Color& c) {
  add_segment(a, b);
  if (colors.size() < segments.size()) colors.resize(segments.size(), color);
  colors.back() = c;
}

void LineSet::add_polyline(const std::vector<Eigen::Vector3f>& p, bool closed) {
  if (p.size() < 2) return;
  const auto first = static_cast<std::uint32_t>(points.size());
  points.insert(points.end(), p.begin(), p.end());
  const auto n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i + 1 < n; ++i) segments.push_back({first + i, first + i + 1});
  if (closed && n > 2) segments.push_back({first + n - 1, first});
  if (!colors.empty()) colors.resize(segments.size(), color);
}

}  // namespace gengrasp::render
