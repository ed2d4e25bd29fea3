// A built picture: a scene, how to frame it and a legend drawn in the image's
// top-left corner once the camera is known. Shared by the builders of the
// project's objects (demonstrations, receptive fields, clusters, query
// densities, candidates) and by `gengrasp render KIND`.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "core/hand/hand_model.h"
#include "render/scene/camera.h"
#include "render/scene/color.h"
#include "render/scene/point_set.h"
#include "render/scene/scene.h"

namespace gengrasp::render {

struct LegendLine {
  LegendLine() = default;
  LegendLine(std::string text_, const Color& color_ = colors::kBlack) : text(std::move(text_)), color(color_) {}

  std::string text;
  Color color = colors::kBlack;
  bool has_swatch = false;  // a square of `swatch` before the text (a colour key)
  Color swatch;
};

// A legend line with a colour key: a square of `swatch`, then the text in black.
LegendLine key_line(const std::string& text, const Color& swatch);

struct Picture {
  Scene scene;
  FitCameraParams fit;          // view direction, up, margin (size set by frame_picture)
  Eigen::AlignedBox3d focus;    // what the camera is fitted to; empty: the whole scene
  std::vector<LegendLine> legend;  // first line is the title
};

// Neutral grey for cloud points that carry no other meaning.
inline constexpr Color kCloudGrey{0.55f, 0.55f, 0.55f};

// The camera that fits `picture` (its focus, else the scene's bounds) at w x h
// from fit.view_direction: just far enough for every corner of the box to be
// in the image (times fit.margin),
// leaving a band at the top of the image free for the legend.
Camera frame_picture(const Picture& picture, int width, int height);

// The scene with the legend added as a node "legend" (layer "legend"): lines
// anchored at the point that `camera` shows at the top-left corner, stacked
// downwards in screen space. Labels are drawn on top of everything.
Scene scene_with_legend(const Picture& picture, const Camera& camera);

// The world point seen at pixel (px, py) (origin top-left, y down) at eye
// depth `depth` in front of the camera.
Eigen::Vector3d unproject_pixel(const Camera& camera, double px, double py, double depth);

// Link `link`'s shapes (visual when it has any, else collision) as meshes in
// the link's own frame, in `color` at `opacity`, on a node named `name` at X_PL.
Node make_link_node(const HandModel& hand, int link, const Pose& X_PL, const Color& color,
                    float opacity, const std::string& name);

// Colour of hand link i in every picture that colours by link: the categorical
// palette without its grey (index 7), which is kept for "no meaning".
Color link_color(int link);

// "%.*f" of v with `digits` after the point.
std::string fixed(double v, int digits);

// Cloud points shaded by height along `up`: light grey low (the table), dark
// grey high, so the object stands out without taking a colour of meaning.
PointSet grey_cloud(const std::vector<Eigen::Vector3f>& p_W, const Eigen::Vector3d& up, float size);

// Adds `p` (in world) to `box` for each finite point.
void extend_box(Eigen::AlignedBox3d& box, const std::vector<Eigen::Vector3f>& p);

}  // namespace gengrasp::render
