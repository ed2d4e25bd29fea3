#include "render/osmesa/osmesa_library.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

// Constants only: no gl* or OSMesa* function declared here is ever called.
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace gengrasp::render::osmesa_internal {
namespace {

std::vector<std::string> candidate_paths() {
  if (const char* env = std::getenv("GENGRASP_OSMESA_LIBRARY"); env && *env) return {env};
  return {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
}

}  // namespace

OsmesaLibrary& OsmesaLibrary::instance() {
  // Constructed once, thread-safely; a failed load throws and is retried by
  // the next call. Deliberately leaked: unloading Mesa at exit can crash.
  static OsmesaLibrary* library = new OsmesaLibrary();
  return *library;
}

OsmesaLibrary::OsmesaLibrary() {
  // llvmpipe draws each tile on one thread, primitives in order, so pictures do
  // not depend on the thread count (measured: byte-identical PNGs with 1, 2
  // and 8 threads). Two threads leave cores to parallel tests; an existing
  // setting wins. Must happen before the first context creates llvmpipe.
  setenv("LP_NUM_THREADS", "2", 0);
  std::string errors;
  for (const std::string& p : candidate_paths()) {
    handle_ = dlopen(p.c_str(), RTLD_LOCAL | RTLD_NOW);
    if (handle_) {
      path_ = p;
      break;
    }
    const char* e = dlerror();
    errors += "\n  " + p + ": " + (e ? e : "not found");
  }
  if (!handle_)
    throw std::runtime_error("cannot load libOSMesa for headless rendering (install libosmesa6):" +
                             errors);
  create_context_ext_ = reinterpret_cast<CreateContextExt>(dlsym(handle_, "OSMesaCreateContextExt"));
  destroy_context_ = reinterpret_cast<DestroyContext>(dlsym(handle_, "OSMesaDestroyContext"));
  make_current_ = reinterpret_cast<MakeCurrent>(dlsym(handle_, "OSMesaMakeCurrent"));
  get_proc_address_ = reinterpret_cast<GetProcAddress>(dlsym(handle_, "OSMesaGetProcAddress"));
  get_integerv_ = reinterpret_cast<GetIntegerv>(dlsym(handle_, "OSMesaGetIntegerv"));
  if (!create_context_ext_ || !destroy_context_ || !make_current_ || !get_proc_address_ ||
      !get_integerv_)
    throw std::runtime_error(path_ + ": lacks the OSMesa entry points this renderer needs");
}

void* OsmesaLibrary::create_context() {
  return create_context_ext_(OSMESA_RGBA, 24, 0, 0, nullptr);
}

void OsmesaLibrary::destroy_context(void* context) {
  if (context) destroy_context_(context);
}

bool OsmesaLibrary::make_current(void* context, std::uint8_t* rgba, int width, int height) {
  if (!make_current_(context, rgba, GL_UNSIGNED_BYTE, width, height)) return false;
  if (!gl_resolved_) resolve_gl();
  return true;
}

void OsmesaLibrary::release_current() { make_current_(nullptr, nullptr, 0, 0, 0); }

void OsmesaLibrary::resolve_gl() {
  std::string missing;
#define GENGRASP_GL_RESOLVE(ret, name, params)                                       \
  gl_.name = reinterpret_cast<ret(*) params>(get_proc_address_("gl" #name));        \
  if (!gl_.name) missing += " gl" #name;
  GENGRASP_GL_FUNCTIONS(GENGRASP_GL_RESOLVE)
#undef GENGRASP_GL_RESOLVE
  if (!missing.empty())
    throw std::runtime_error(path_ + ": OSMesaGetProcAddress has no" + missing);
  int w = 0, h = 0;
  get_integerv_(OSMESA_MAX_WIDTH, &w);
  get_integerv_(OSMESA_MAX_HEIGHT, &h);
  if (w > 0 && h > 0) max_size_ = std::min(std::min(w, h), 16384);
  gl_resolved_ = true;
}

GlxBindingGuard::GlxBindingGuard() {
  // Only libGL's own GLX entry points, and only when something already loaded it.
  using GetPointer = void* (*)();
  using GetDrawable = unsigned long (*)();
  const auto get_context = reinterpret_cast<GetPointer>(dlsym(RTLD_DEFAULT, "glXGetCurrentContext"));
  if (!get_context) return;
  context_ = get_context();
  if (!context_) return;
  const auto get_display = reinterpret_cast<GetPointer>(dlsym(RTLD_DEFAULT, "glXGetCurrentDisplay"));
  const auto get_draw = reinterpret_cast<GetDrawable>(dlsym(RTLD_DEFAULT, "glXGetCurrentDrawable"));
  const auto get_read =
      reinterpret_cast<GetDrawable>(dlsym(RTLD_DEFAULT, "glXGetCurrentReadDrawable"));
  make_context_current_ =
      reinterpret_cast<MakeContextCurrent>(dlsym(RTLD_DEFAULT, "glXMakeContextCurrent"));
  if (!get_display || !get_draw || !get_read || !make_context_current_) {
    context_ = nullptr;
    return;
  }
  display_ = get_display();
  draw_ = get_draw();
  read_ = get_read();
}

GlxBindingGuard::~GlxBindingGuard() {
  if (!context_ || !display_) return;
  // Binding the same context again is a no-op for libglvnd; unbind first.
  make_context_current_(display_, 0, 0, nullptr);
  make_context_current_(display_, draw_, read_, context_);
}

}  // namespace gengrasp::render::osmesa_internal
