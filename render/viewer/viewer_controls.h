// What the interactive viewer does with keys and picks, in plain data and
// free functions (no VTK): numbered layers, the help text, the node nearest a
// picked point. The window itself is render/viewer/viewer.h.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/scene/draw_list.h"
#include "render/scene/scene.h"

namespace gengrasp::render {

// A key as the window reports it: its X key symbol ("n", "1", "Escape", "Left").
struct KeyEvent {
  std::string key;
  bool ctrl = false;
  bool alt = false;
  bool shift = false;
};

// A point picked with shift + left click: the vertex of drawn geometry nearest
// the click, and the scene node it belongs to.
struct PickEvent {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::string node;       // "a/b/c" path of the nearest node; empty when nothing is drawn
  double distance = 0.0;  // from p_W to that node's nearest drawn vertex or point [m]
};

// What a key handler did with a key.
enum class KeyAction {
  kIgnored,  // not its key: the viewer's own bindings get it
  kHandled,  // done (the window is redrawn)
  kQuit,     // done, and the viewer closes
};

// A line of the help: the keys and what they do.
struct KeyHelp {
  std::string keys;
  std::string action;
};

// Layers reachable by number keys: scene.layers() (sorted), the first nine
// numbered 1..9.
std::vector<std::string> numbered_layers(const Scene& scene);

// Shows or hides numbered layer `number` (1-based); 0 shows every layer.
// Returns false when there is no such layer.
bool toggle_numbered_layer(Scene& scene, int number);

// The viewer's own key bindings (mouse, layers, picking, camera, help, quit).
std::vector<KeyHelp> viewer_key_help();

// The help shown by `h`: `extra` bindings (e.g. candidate review) first, then
// the viewer's, then the numbered layers with their state.
std::string help_text(const Scene& scene, const std::vector<KeyHelp>& extra);

// The drawn node nearest `p_W` (over mesh vertices, points and line ends).
PickEvent nearest_node(const DrawList& list, const Eigen::Vector3d& p_W);

// "picked (x, y, z) m, node 'a/b' (0.4 mm away)": what the viewer prints.
std::string describe_pick(const PickEvent& pick);

}  // namespace gengrasp::render
