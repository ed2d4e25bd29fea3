// A scene: the root node, the background and which named layers are hidden.
// Backends (OSMesa image, VTK window) draw a Scene through the same Camera.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "render/scene/color.h"
#include "render/scene/node.h"

namespace gengrasp::render {

struct Scene {
  Node root{"world"};  // root.X_PN is the world frame itself
  Color background = colors::kBackground;
  std::set<std::string> hidden_layers;  // a layer not listed is shown

  void set_layer_visible(const std::string& layer, bool visible);
  bool layer_visible(const std::string& layer) const;
  // Every non-empty layer name used by some node, sorted.
  std::vector<std::string> layers() const;

  friend bool operator==(const Scene& a, const Scene& b) {
    return a.root == b.root && a.background == b.background &&
           a.hidden_layers == b.hidden_layers;
  }
};

}  // namespace gengrasp::render
