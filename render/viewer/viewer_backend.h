// The window behind render::Viewer, as a plugin: libgengrasp_viewer_vtk.so
// (render/viewer/vtk/, PCL's visualiser and VTK) is opened with dlopen only
// when a window is asked for, so that the commands that draw no window do not
// load VTK, PCL's visualisation, libGL and MPI (about 80 libraries, 0.3 s at
// every start on the development machine).
//
// The backend draws what the viewer flattened and reports raw input; the
// viewer (viewer.cc) owns the scene, the layers, the keys and the picks.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/builders/picture.h"
#include "render/image/image.h"
#include "render/scene/camera.h"
#include "render/scene/color.h"
#include "render/scene/draw_list.h"
#include "render/scene/lighting.h"
#include "render/viewer/viewer_controls.h"

namespace gengrasp::render {

struct BackendOptions {
  std::string title = "gengrasp";
  Lighting lighting;
};

class ViewerBackend {
 public:
  virtual ~ViewerBackend() = default;

  // Replaces what is drawn.
  virtual void draw(const DrawList& list, const Color& background) = 0;
  // Looks through `camera` (window sized to it) with clipping range [near_clip, far_clip].
  virtual void set_camera(const Camera& camera, double near_clip, double far_clip) = 0;
  virtual Camera camera() const = 0;
  virtual void set_legend(const std::vector<LegendLine>& legend) = 0;
  virtual void set_status(const std::string& text) = 0;
  virtual void set_help(const std::string& text, bool visible) = 0;
  virtual void render() = 0;
  // The point of drawn geometry under pixel (x, y) (origin top-left), if any.
  virtual std::optional<Eigen::Vector3d> pick_at(int x, int y) = 0;
  // Draws and reads the window's pixels.
  virtual Image grab() = 0;
  // Handles the window's events for about `milliseconds`; false once the window was closed.
  virtual bool process_events(int milliseconds) = 0;
  // A slider along the bottom of the window that the mouse drags (a time slider): shown with
  // `value` in [min, max], its label formatted by `format` (printf, one double); hidden when
  // max <= min. Dragging it calls on_slider with the value it was dragged to.
  virtual void set_slider(double min, double max, double value, const std::string& format) = 0;
  // A left-button drag from pixel (x0, y0) to (x1, y1) (origin top-left) through the window's
  // event handling, as the mouse does it (tests).
  virtual void drag(int x0, int y0, int x1, int y1) = 0;

  // Set by the viewer: every key (true: taken, the backend's own bindings do
  // not see it) and every shift+click pick.
  std::function<bool(const KeyEvent&)> on_key;
  std::function<void(const Eigen::Vector3d&)> on_pick;
  std::function<void(double)> on_slider;
};

// The plugin's entry point (extern "C", looked up by name).
using CreateViewerBackend = ViewerBackend* (*)(const BackendOptions* options, std::string* error);
inline constexpr const char* kCreateViewerBackend = "gengrasp_create_viewer_backend";

// Loads the VTK plugin (once per process) and opens a window. Throws
// std::runtime_error saying what is missing (the plugin, a display).
// The plugin is looked for at $GENGRASP_VIEWER_PLUGIN, beside the program,
// and where the build put it.
std::unique_ptr<ViewerBackend> open_viewer_backend(const BackendOptions& options);

}  // namespace gengrasp::render
