#include "render/scene/node.h"

#include <algorithm>

namespace gengrasp::render {
namespace {

template <class NodeT>
NodeT* find_path(NodeT& n, const std::string& path) {
  NodeT* cur = &n;
  std::size_t start = 0;
  while (cur && start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    NodeT* next = nullptr;
    for (auto& c : cur->children)
      if (c.name == part) {
        next = &c;
        break;
      }
    cur = next;
    start = end + 1;
  }
  return cur;
}

}  // namespace

const Node* Node::find(const std::string& path) const {
  return path.empty() ? this : find_path(*this, path);
}
Node* Node::find(const std::string& path) { return path.empty() ? this : find_path(*this, path); }

bool operator==(const Node& a, const Node& b) {
  return a.name == b.name && a.X_PN.matrix() == b.X_PN.matrix() && a.layer == b.layer &&
         a.geometry == b.geometry && a.children == b.children;
}

}  // namespace gengrasp::render
