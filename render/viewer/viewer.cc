// The viewer over its window plugin (viewer_backend.h): the scene, its layers,
// the key bindings, picks and the event loop live here; the plugin draws.
#include "render/viewer/viewer.h"

#include <dlfcn.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "render/viewer/viewer_backend.h"

namespace gengrasp::render {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginName = "libgengrasp_viewer_vtk.so";

std::vector<std::string> plugin_candidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("GENGRASP_VIEWER_PLUGIN"); env && *env) out.push_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back((exe.parent_path() / kPluginName).string());
    out.push_back((exe.parent_path() / "../lib/gengrasp" / kPluginName).lexically_normal().string());
  }
#ifdef GENGRASP_VIEWER_PLUGIN_PATH
  out.push_back(GENGRASP_VIEWER_PLUGIN_PATH);  // where this build put it
#endif
  return out;
}

// Opened once per process, never closed (VTK and Mesa do not unload cleanly).
CreateViewerBackend plugin_entry() {
  static std::mutex mutex;
  static CreateViewerBackend entry = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (entry) return entry;
  std::string errors;
  for (const std::string& path : plugin_candidates()) {
    if (!fs::exists(path)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      errors += "\n  " + path + ": " + (e ? e : "cannot be loaded");
      continue;
    }
    entry = reinterpret_cast<CreateViewerBackend>(dlsym(handle, kCreateViewerBackend));
    if (entry) return entry;
    errors += "\n  " + path + ": has no " + kCreateViewerBackend;
  }
  throw std::runtime_error(std::string("cannot load the window plugin ") + kPluginName +
                           (errors.empty() ? " (not found beside the program nor at $GENGRASP_VIEWER_PLUGIN)" : ":" + errors));
}

}  // namespace

std::unique_ptr<ViewerBackend> open_viewer_backend(const BackendOptions& options) {
  const CreateViewerBackend create = plugin_entry();
  std::string error;
  ViewerBackend* backend = create(&options, &error);
  if (!backend) throw std::runtime_error("cannot open a window: " + error);
  return std::unique_ptr<ViewerBackend>(backend);
}

struct Viewer::Impl {
  Viewer* self = nullptr;
  ViewerOptions options;
  std::unique_ptr<ViewerBackend> backend;
  Scene scene;
  DrawList list;
  Camera camera;  // as last set (r goes back to it)
  std::vector<KeyHelp> extra_help;
  bool help_visible = false;
  KeyHandler key_handler;
  PickHandler pick_handler;
  TickHandler tick_handler;
  SliderHandler slider_handler;
  bool quit = false;
  bool window_closed = false;

  void draw() {
    list = flatten(scene, options.flatten);
    backend->draw(list, scene.background);
    update_help();
  }
  void apply_camera() {
    const auto [near_clip, far_clip] = clip_range(camera, bounds(list));
    backend->set_camera(camera, near_clip, far_clip);
  }
  void update_help() { backend->set_help(help_text(scene, extra_help), help_visible); }
  bool on_key(const KeyEvent& e);
  PickEvent on_pick(const Eigen::Vector3d& p_W);
};

bool Viewer::Impl::on_key(const KeyEvent& e) {
  if (key_handler) {
    const KeyAction a = key_handler(e, *self);
    if (a == KeyAction::kQuit) quit = true;
    if (a != KeyAction::kIgnored) {
      backend->render();
      return true;
    }
  }
  if (e.ctrl || e.alt) return false;  // PCL's ctrl+s / ctrl+r (camera), alt+...
  const std::string& k = e.key;
  if (k.size() == 1 && k[0] >= '0' && k[0] <= '9') {
    if (toggle_numbered_layer(scene, k[0] - '0')) {
      draw();
      backend->render();
    }
    return true;
  }
  if (k == "h" || k == "H") {
    help_visible = !help_visible;
    update_help();
    backend->render();
    return true;
  }
  if (k == "q" || k == "Q" || k == "Escape") {
    quit = true;
    return true;
  }
  if (k == "c" || k == "C") {
    // The view as --camera takes it: found here by hand, rendered headless the same.
    const std::string text = "--camera " + camera_view_text(backend->camera());
    std::cout << text << std::endl;
    backend->set_status(text);
    backend->render();
    return true;
  }
  if (k == "r" || k == "R") {
    apply_camera();
    backend->render();
    return true;
  }
  // Review keys nobody took: kept from PCL, whose 'p' turns every actor into points.
  if (k == "n" || k == "p" || k == "a" || k == "N" || k == "P" || k == "A") return true;
  return false;
}

PickEvent Viewer::Impl::on_pick(const Eigen::Vector3d& p_W) {
  const PickEvent pick = nearest_node(list, p_W);
  const std::string text = describe_pick(pick);
  if (options.print_picks) std::cout << text << std::endl;
  backend->set_status(text);
  if (pick_handler) pick_handler(pick, *self);
  backend->render();
  return pick;
}

Viewer::Viewer(const ViewerOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!display_available(&why)) throw std::runtime_error("cannot open a window: " + why);
  impl_->self = this;
  impl_->options = options;
  BackendOptions bo;
  bo.title = options.title;
  bo.lighting = options.lighting;
  impl_->backend = open_viewer_backend(bo);
  impl_->backend->on_key = [this](const KeyEvent& e) { return impl_->on_key(e); };
  impl_->backend->on_pick = [this](const Eigen::Vector3d& p) { impl_->on_pick(p); };
  impl_->backend->on_slider = [this](double v) {
    if (impl_->slider_handler) impl_->slider_handler(v, *this);
    impl_->backend->render();
  };
  impl_->update_help();
}

Viewer::~Viewer() = default;

void Viewer::set_scene(const Scene& scene) {
  impl_->scene = scene;
  impl_->draw();
}

const Scene& Viewer::scene() const { return impl_->scene; }

void Viewer::set_camera(const Camera& camera) {
  impl_->camera = camera;
  impl_->apply_camera();
}

Camera Viewer::camera() const { return impl_->backend->camera(); }

void Viewer::set_legend(const std::vector<LegendLine>& legend) { impl_->backend->set_legend(legend); }

void Viewer::set_status(const std::string& text) { impl_->backend->set_status(text); }

void Viewer::set_extra_help(const std::vector<KeyHelp>& keys) {
  impl_->extra_help = keys;
  impl_->update_help();
}

void Viewer::set_help_visible(bool visible) {
  impl_->help_visible = visible;
  impl_->update_help();
}

bool Viewer::help_visible() const { return impl_->help_visible; }

void Viewer::set_key_handler(KeyHandler handler) { impl_->key_handler = std::move(handler); }

void Viewer::set_pick_handler(PickHandler handler) { impl_->pick_handler = std::move(handler); }

void Viewer::set_tick_handler(TickHandler handler) { impl_->tick_handler = std::move(handler); }

void Viewer::set_slider(double min, double max, double value, const std::string& format) {
  impl_->backend->set_slider(min, max, value, format);
}

void Viewer::set_slider_handler(SliderHandler handler) { impl_->slider_handler = std::move(handler); }

void Viewer::drag(int x0, int y0, int x1, int y1) { impl_->backend->drag(x0, y0, x1, y1); }

void Viewer::press_key(const KeyEvent& key) { impl_->on_key(key); }

std::optional<PickEvent> Viewer::pick_at(int x, int y) {
  const std::optional<Eigen::Vector3d> p = impl_->backend->pick_at(x, y);
  if (!p) return std::nullopt;
  return impl_->on_pick(*p);
}

Image Viewer::grab() { return impl_->backend->grab(); }

void Viewer::run(double seconds) {
  using clock = std::chrono::steady_clock;
  impl_->backend->render();
  const auto start = clock::now();
  auto last_tick = start;
  while (!impl_->quit && !impl_->window_closed) {
    const auto now = clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (seconds >= 0 && elapsed >= seconds) break;
    if (impl_->tick_handler) {
      const double dt = std::chrono::duration<double>(now - last_tick).count();
      last_tick = now;
      if (impl_->tick_handler(dt, *this)) impl_->backend->render();
    }
    impl_->window_closed = !impl_->backend->process_events(20);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void Viewer::quit() { impl_->quit = true; }

bool Viewer::quitting() const { return impl_->quit || impl_->window_closed; }

bool display_available(std::string* why) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    if (why) *why = "DISPLAY is not set (no X server; `gengrasp render` draws pictures without one)";
    return false;
  }
  // libX11 through dlopen: nothing here links or includes Xlib.
  void* x11 = dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
  if (!x11) {
    if (why) *why = "libX11.so.6 cannot be loaded";
    return false;
  }
  using OpenDisplay = void* (*)(const char*);
  using CloseDisplay = int (*)(void*);
  const auto open_display = reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay"));
  const auto close_display = reinterpret_cast<CloseDisplay>(dlsym(x11, "XCloseDisplay"));
  void* dpy = open_display ? open_display(display) : nullptr;
  if (!dpy) {
    if (why) *why = std::string("cannot connect to the X server at DISPLAY=") + display;
    return false;
  }
  close_display(dpy);
  return true;
}

}  // namespace gengrasp::render
