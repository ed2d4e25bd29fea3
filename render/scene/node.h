// Scene nodes: a name, a pose in the parent's frame, a layer, geometry in the
// node's own frame, and children. A hand is a node whose children are its links.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/common/pose.h"
#include "render/scene/geometry.h"

namespace gengrasp::render {

struct Node {
  std::string name;
  Pose X_PN = Pose::Identity();  // this node N in its parent's frame P
  std::string layer;  // empty: the parent's layer (the root's empty layer is always shown)
  std::vector<Geometry> geometry;  // each in this node's frame
  std::vector<Node> children;

  Node() = default;
  explicit Node(std::string name_, const Pose& X_PN_ = Pose::Identity(), std::string layer_ = {})
      : name(std::move(name_)), X_PN(X_PN_), layer(std::move(layer_)) {}

  // Adds geometry; returns this node so calls can be chained.
  template <class G>
  Node& add(G g) {
    geometry.emplace_back(std::move(g));
    return *this;
  }
  // Adds a child and returns it. The reference is valid until the next add_child.
  Node& add_child(Node child) {
    children.push_back(std::move(child));
    return children.back();
  }

  // The descendant at "a/b/c" (names of children from here), or nullptr.
  const Node* find(const std::string& path) const;
  Node* find(const std::string& path);
};

// Exact equality, recursively (poses compared element by element).
bool operator==(const Node& a, const Node& b);
inline bool operator!=(const Node& a, const Node& b) { return !(a == b); }

}  // namespace gengrasp::render
