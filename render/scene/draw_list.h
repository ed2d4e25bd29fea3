// A scene flattened to world-space draw items: what a backend draws. Arrows and
// frames become meshes; hidden layers are left out; colours are per element.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/scene/color.h"
#include "render/scene/primitives.h"
#include "render/scene/scene.h"
#include "render/scene/text_label.h"

namespace gengrasp::render {

struct DrawMesh {
  std::string node;                   // path of the owning node, "a/b/c"
  std::vector<Eigen::Vector3f> p_W;   // vertices
  std::vector<Eigen::Vector3f> n_W;   // unit normals, one per vertex
  std::vector<Color> colors;          // one per vertex
  std::vector<std::array<std::uint32_t, 3>> triangles;
  float opacity = 1.0f;
};

struct DrawPoints {
  std::string node;
  std::vector<Eigen::Vector3f> p_W;
  std::vector<Color> colors;  // one per point
  std::vector<float> sizes;   // one per point, output pixels
  float opacity = 1.0f;
};

struct DrawLines {
  std::string node;
  std::vector<Eigen::Vector3f> p_W;  // two per segment
  std::vector<Color> colors;         // one per segment
  float width = 1.5f;                // output pixels
  float opacity = 1.0f;
};

struct DrawText {
  std::string node;
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();
  TextLabel label;  // label.position is ignored: p_W is the anchor
};

struct DrawList {
  std::vector<DrawMesh> meshes;
  std::vector<DrawPoints> points;
  std::vector<DrawLines> lines;
  std::vector<DrawText> texts;
};

struct FlattenParams {
  Tessellation arrow_tessellation{24, 8};  // of arrows and coordinate frames
};

// Walks the scene: X_WN = X_WP * X_PN down the tree; a node is drawn when its
// layer (its own, or its parent's when empty) is visible.
DrawList flatten(const Scene& scene, const FlattenParams& params = {});

// Axis-aligned bounds of everything drawn (text anchors included).
Eigen::AlignedBox3d bounds(const DrawList& list);
Eigen::AlignedBox3d scene_bounds(const Scene& scene);

}  // namespace gengrasp::render
