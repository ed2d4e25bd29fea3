#include "render/viewer/viewer_controls.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace gengrasp::render {

std::vector<std::string> numbered_layers(const Scene& scene) {
  std::vector<std::string> layers = scene.layers();
  if (layers.size() > 9) layers.resize(9);
  return layers;
}

bool toggle_numbered_layer(Scene& scene, int number) {
  if (number == 0) {
    scene.hidden_layers.clear();
    return true;
  }
  const std::vector<std::string> layers = numbered_layers(scene);
  if (number < 1 || number > static_cast<int>(layers.size())) return false;
  const std::string& layer = layers[static_cast<std::size_t>(number - 1)];
  scene.set_layer_visible(layer, !scene.layer_visible(layer));
  return true;
}

std::vector<KeyHelp> viewer_key_help() {
  return {{"left drag", "rotate"},
          {"middle drag", "pan"},
          {"wheel, right drag", "zoom"},
          {"shift+click", "pick: print the point and its node"},
          {"1-9", "show / hide layer N (listed below)"},
          {"0", "show every layer"},
          {"r", "back to the first camera"},
          {"c", "print the camera (as --camera takes it)"},
          {"j", "screenshot (screenshot-TIME.png)"},
          {"w / s", "wireframe / surface"},
          {"h", "show / hide this help"},
          {"q, Esc", "quit"}};
}

std::string help_text(const Scene& scene, const std::vector<KeyHelp>& extra) {
  std::string out = "Keys\n";
  auto add = [&out](const KeyHelp& k) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-18s %s\n", k.keys.c_str(), k.action.c_str());
    out += line;
  };
  for (const KeyHelp& k : extra) add(k);
  for (const KeyHelp& k : viewer_key_help()) add(k);
  const std::vector<std::string> layers = numbered_layers(scene);
  if (!layers.empty()) out += "Layers\n";
  for (std::size_t i = 0; i < layers.size(); ++i)
    out += "  " + std::to_string(i + 1) + " [" + (scene.layer_visible(layers[i]) ? "x" : " ") + "] " + layers[i] + "\n";
  return out;
}

PickEvent nearest_node(const DrawList& list, const Eigen::Vector3d& p_W) {
  PickEvent pick;
  pick.p_W = p_W;
  const Eigen::Vector3f p = p_W.cast<float>();
  float best = std::numeric_limits<float>::infinity();
  auto consider = [&](const std::vector<Eigen::Vector3f>& points, const std::string& node) {
    for (const Eigen::Vector3f& q : points) {
      const float d = (q - p).squaredNorm();
      if (d < best) {
        best = d;
        pick.node = node;
      }
    }
  };
  for (const DrawMesh& m : list.meshes) consider(m.p_W, m.node);
  for (const DrawPoints& s : list.points) consider(s.p_W, s.node);
  for (const DrawLines& l : list.lines) consider(l.p_W, l.node);
  pick.distance = pick.node.empty() ? 0.0 : std::sqrt(static_cast<double>(best));
  return pick;
}

std::string describe_pick(const PickEvent& pick) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "picked (%.4f, %.4f, %.4f) m", pick.p_W.x(), pick.p_W.y(), pick.p_W.z());
  std::string out = buf;
  if (pick.node.empty()) return out + ", no node drawn";
  std::snprintf(buf, sizeof buf, " (%.1f mm away)", 1000.0 * pick.distance);
  return out + ", node '" + pick.node + "'" + buf;
}

}  // namespace gengrasp::render
