#include "render/scene/scene.h"

namespace gengrasp::render {
namespace {

void collect_layers(const Node& n, std::set<std::string>& out) {
  if (!n.layer.empty()) out.insert(n.layer);
  for (const Node& c : n.children) collect_layers(c, out);
}

}  // namespace

void Scene::set_layer_visible(const std::string& layer, bool visible) {
  if (visible)
    hidden_layers.erase(layer);
  else
    hidden_layers.insert(layer);
}

bool Scene::layer_visible(const std::string& layer) const {
  return layer.empty() || hidden_layers.count(layer) == 0;
}

std::vector<std::string> Scene::layers() const {
  std::set<std::string> s;
  collect_layers(root, s);
  return {s.begin(), s.end()};
}

}  // namespace gengrasp::render
