// Interactive backend: a window (VTK through PCL's visualiser,
// pcl::visualization::PCLVisualizer) that draws a Scene as the headless OSMesa
// backend does (same flattening, camera, headlight and colours), with the usual
// mouse camera, keys and point picking.
//
// Keys: 1-9 show / hide the scene's numbered layers (0 shows all), h toggles
// the help in the window, q / Esc quit, shift + left click picks a point (it is
// printed with the nearest node); a key handler set by the app sees every key
// first (e.g. n / p / a of the candidate review); PCL's own keys (r, c, j, w,
// s, +, -, ...) get the rest.
//
// No VTK, PCL or GL here: the window is a plugin (libgengrasp_viewer_vtk.so,
// render/viewer/vtk/) opened with dlopen when the first Viewer is made, so that
// programs which draw no window never load VTK (viewer_backend.h). Both
// backends can be used in one process: the OSMesa renderer binds the window's
// GLX context again after each render (render/osmesa/osmesa_library.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/builders/picture.h"
#include "render/image/image.h"
#include "render/scene/camera.h"
#include "render/scene/draw_list.h"
#include "render/scene/lighting.h"
#include "render/scene/scene.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::render {

struct ViewerOptions {
  std::string title = "gengrasp";
  Lighting lighting;      // the OSMesa backend's by default, so both shade alike
  FlattenParams flatten;  // likewise
  bool print_picks = true;  // print every pick on stdout
};

class Viewer;
// Sees every key before the viewer's own bindings.
using KeyHandler = std::function<KeyAction(const KeyEvent&, Viewer&)>;
using PickHandler = std::function<void(const PickEvent&, Viewer&)>;
// Called about every 20 ms of the event loop with the seconds since the last call (an
// animation); returns true when it changed the scene, which is then drawn.
using TickHandler = std::function<bool(double dt, Viewer&)>;
// Called with the value the operator dragged the slider to (set_slider).
using SliderHandler = std::function<void(double value, Viewer&)>;

class Viewer {
 public:
  // Opens the window. Throws std::runtime_error when there is no X display
  // (check display_available() first to say so politely).
  explicit Viewer(const ViewerOptions& options = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Draws `scene` (keeping the camera).
  void set_scene(const Scene& scene);
  const Scene& scene() const;
  // Looks through `camera` and sizes the window to camera.width x camera.height.
  void set_camera(const Camera& camera);
  // The camera as the mouse left it (clipping range as VTK chose it).
  Camera camera() const;
  // Lines drawn in the window's top-left corner (a title, colour keys).
  void set_legend(const std::vector<LegendLine>& legend);
  // One line at the bottom-left (the last pick, the candidate shown, ...).
  void set_status(const std::string& text);
  // Bindings the app's key handler adds, listed first in the help.
  void set_extra_help(const std::vector<KeyHelp>& keys);
  void set_help_visible(bool visible);
  bool help_visible() const;

  void set_key_handler(KeyHandler handler);
  void set_pick_handler(PickHandler handler);
  void set_tick_handler(TickHandler handler);
  // A slider along the window's bottom that the mouse drags (e.g. a trial's time): `value` in
  // [min, max], labelled by the printf `format`; hidden when max <= min. Its handler sees each
  // value dragged to.
  void set_slider(double min, double max, double value, const std::string& format = "%.2f s");
  void set_slider_handler(SliderHandler handler);
  // A left-button drag between two pixels (origin top-left), as the mouse makes it (tests).
  void drag(int x0, int y0, int x1, int y1);

  // A key, through the same bindings as a key pressed in the window.
  void press_key(const KeyEvent& key);
  // Picks at pixel (x, y) (origin top-left) as shift + left click does;
  // nothing when no geometry is under it.
  std::optional<PickEvent> pick_at(int x, int y);

  // Draws now and returns the window's pixels (camera.width x camera.height).
  Image grab();
  // Runs the event loop until quit() (q, Esc, a handler's kQuit, the window
  // closed) or, when seconds >= 0, until that many seconds have passed. Returns
  // at once when quit() was called before.
  void run(double seconds = -1.0);
  void quit();
  bool quitting() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when an X display can be opened (DISPLAY set and the server there);
// otherwise false and `why` says why.
bool display_available(std::string* why = nullptr);

}  // namespace gengrasp::render
