#include "render/builders/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/builders/hand_builder.h"
#include "render/scene/draw_list.h"
#include "render/scene/point_set.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {

namespace {

// The camera looking at the box's centre from fit.view_direction, just far
// enough for every corner to fall inside the image (times fit.margin).
Camera tight_camera(const Eigen::AlignedBox3d& box, const FitCameraParams& fit) {
  Camera c;
  c.width = fit.width;
  c.height = fit.height;
  c.vertical_fov_deg = fit.vertical_fov_deg;
  c.up = fit.up;
  c.at = box.center();
  const Eigen::Vector3d back = fit.view_direction.normalized();
  const Eigen::Vector3d right = fit.up.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  const double tan_v = std::tan(fit.vertical_fov_deg * M_PI / 360.0);
  const double tan_h = tan_v * fit.width / static_cast<double>(fit.height);
  double distance = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d d = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - c.at;
    const double toward = d.dot(back);  // corners nearer the eye need more room
    distance = std::max(distance, toward + std::abs(d.dot(right)) * fit.margin / tan_h);
    distance = std::max(distance, toward + std::abs(d.dot(up)) * fit.margin / tan_v);
  }
  c.from = c.at + back * std::max(distance, 1e-3);
  return c;
}

}  // namespace

Camera frame_picture(const Picture& picture, int width, int height) {
  FitCameraParams fit = picture.fit;
  fit.width = width;
  fit.height = height;
  const Eigen::AlignedBox3d box = picture.focus.isEmpty() ? scene_bounds(picture.scene) : picture.focus;
  const int lines = static_cast<int>(picture.legend.size());
  const double needed = (16.0 + 22.0 * lines) / height;
  Camera c = tight_camera(box, fit);
  const Eigen::Vector3d back = c.from - c.at;
  std::size_t chars = 0;
  for (const LegendLine& l : picture.legend) chars = std::max(chars, l.text.size() + (l.has_swatch ? 2 : 0));
  const double side = (24.0 + 12.0 * static_cast<double>(chars)) / width;
  if (needed > 0.45 && side <= 0.55) {
    // A legend too tall for a band over the scene (a hand's links, one line each) but narrow
    // takes a column on the left instead: step back so the fit fills the image right of it, and
    // look left of the scene by half the column.
    const double d = back.norm() / (1.0 - side);
    c.from = c.at + back.normalized() * d;
    const Eigen::Vector3d up_eye = (c.up - c.up.dot(back.normalized()) * back.normalized()).normalized();
    const Eigen::Vector3d right_eye = (-back.normalized()).cross(up_eye).normalized();
    const double aspect = static_cast<double>(width) / static_cast<double>(height);
    const double shift = 0.5 * side * 2.0 * d * std::tan(c.vertical_fov_deg * M_PI / 360.0) * aspect;
    c.from -= right_eye * shift;
    c.at -= right_eye * shift;
    return c;
  }
  const double band = lines == 0 ? 0.0 : std::min(0.45, needed);
  // Step back so the fit fills the image below the band, then move the view up by half the band.
  const double d = back.norm() / (1.0 - band);
  c.from = c.at + back.normalized() * d;
  const Eigen::Vector3d up_eye = (c.up - c.up.dot(back.normalized()) * back.normalized()).normalized();
  const double shift = 0.5 * band * 2.0 * d * std::tan(c.vertical_fov_deg * M_PI / 360.0);
  c.from += up_eye * shift;
  c.at += up_eye * shift;
  return c;
}

Eigen::Vector3d unproject_pixel(const Camera& camera, double px, double py, double depth) {
  const double tan_half = std::tan(camera.vertical_fov_deg * M_PI / 360.0);
  const double aspect = static_cast<double>(camera.width) / static_cast<double>(camera.height);
  const double x_ndc = 2.0 * px / camera.width - 1.0;
  const double y_ndc = 1.0 - 2.0 * py / camera.height;
  const Eigen::Vector4d p_E(x_ndc * depth * tan_half * aspect, y_ndc * depth * tan_half, -depth, 1.0);
  const Eigen::Vector4d p_W = view_matrix(camera).inverse() * p_E;
  return p_W.head<3>();
}

LegendLine key_line(const std::string& text, const Color& swatch) {
  LegendLine line;
  line.text = text;
  line.has_swatch = true;
  line.swatch = swatch;
  return line;
}

Scene scene_with_legend(const Picture& picture, const Camera& camera) {
  Scene scene = picture.scene;
  if (picture.legend.empty()) return scene;
  constexpr int kTitleHeight = 14;
  constexpr int kLineHeight = 14;
  constexpr double kSwatch = 12.0;  // pixels
  const double depth = (camera.at - camera.from).norm();
  Node legend("legend", Pose::Identity(), "legend");
  PointSet swatches;
  swatches.size = static_cast<float>(kSwatch);
  double top = 10.0;  // pixel row of the top of the current line
  for (std::size_t i = 0; i < picture.legend.size(); ++i) {
    const LegendLine& line = picture.legend[i];
    const int height = i == 0 ? kTitleHeight : kLineHeight;
    double left = 8.0;
    if (line.has_swatch) {
      swatches.positions.push_back(
          unproject_pixel(camera, left + kSwatch / 2, top + height / 2.0, depth).cast<float>());
      swatches.colors.push_back(line.swatch);
      left += kSwatch + 6.0;
    }
    TextLabel label;
    label.position = unproject_pixel(camera, left, top + height, depth);
    label.text = line.text;
    label.color = line.color;
    label.pixel_height = height;
    label.offset_x = 0;
    label.offset_y = 0;
    legend.add(std::move(label));
    top += height + (i == 0 ? 10 : 8);
  }
  if (!swatches.positions.empty()) legend.add(std::move(swatches));
  scene.root.add_child(std::move(legend));
  return scene;
}

Node make_link_node(const HandModel& hand, int link, const Pose& X_PL, const Color& color,
                    float opacity, const std::string& name) {
  Node node(name, X_PL);
  const HandLink& l = hand.link(link);
  bool has_visual = false;
  for (const Shape& s : l.visual) has_visual = has_visual || s.has_geometry();
  for (const Shape& s : has_visual ? l.visual : l.collision) {
    DisplayMesh m = shape_mesh(s, color, Tessellation{24, 12});
    if (m.triangles.empty()) continue;
    m.opacity = opacity;
    node.add(std::move(m));
  }
  return node;
}

Color link_color(int link) {
  // The palette's nine hues (its grey, 7, skipped), then each lighter (towards white) and darker:
  // 27 distinct colours, so that a hand's links do not share one (the five-finger hand has 16).
  const int k = ((link % 27) + 27) % 27;
  const int i = k % 9;
  const Color c = categorical_color(i >= 7 ? i + 1 : i);
  if (k < 9) return c;
  if (k < 18) return Color{c.r + 0.5f * (1.0f - c.r), c.g + 0.5f * (1.0f - c.g), c.b + 0.5f * (1.0f - c.b)};
  return Color{0.55f * c.r, 0.55f * c.g, 0.55f * c.b};
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

PointSet grey_cloud(const std::vector<Eigen::Vector3f>& p_W, const Eigen::Vector3d& up, float size) {
  PointSet out;
  out.size = size;
  const Eigen::Vector3f u = up.normalized().cast<float>();
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (const auto& p : p_W)
    if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())) {
      out.positions.push_back(p);
      lo = std::min(lo, u.dot(p));
      hi = std::max(hi, u.dot(p));
    }
  const float range = hi - lo > 1e-6f ? hi - lo : 1.0f;
  for (const auto& p : out.positions) {
    const float g = 0.72f - 0.42f * (u.dot(p) - lo) / range;
    out.colors.push_back({g, g, g * 1.02f});
  }
  return out;
}

void extend_box(Eigen::AlignedBox3d& box, const std::vector<Eigen::Vector3f>& p) {
  for (const auto& q : p)
    if (std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z())) box.extend(q.cast<double>());
}

}  // namespace gengrasp::render
