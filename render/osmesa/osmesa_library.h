// Internal to the OSMesa backend: libOSMesa loaded at run time.
//
// The trap: libOSMesa exports the same gl* symbols as the libGL that VTK links,
// and whichever the dynamic linker binds first receives the other's calls
// (an OSMesa context then renders nothing, with no error). So gengrasp_render
// never links libOSMesa or libGL: the library is opened with
// dlopen(RTLD_LOCAL | RTLD_NOW), the OSMesa* functions come from dlsym on that
// handle, and every gl* function from OSMesaGetProcAddress (gl_functions.h).
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "render/osmesa/gl_functions.h"

namespace gengrasp::render::osmesa_internal {

class OsmesaLibrary {
 public:
  // The process's one instance, loaded on first use (never unloaded). Throws
  // std::runtime_error saying what is missing when libOSMesa cannot be used.
  static OsmesaLibrary& instance();

  // An RGBA context with a 24-bit depth buffer; nullptr on failure.
  void* create_context();
  void destroy_context(void* context);
  // Binds `context` to `rgba` (width * height * 4 bytes, row 0 at the bottom)
  // on this thread. The first successful call also resolves the GL table.
  bool make_current(void* context, std::uint8_t* rgba, int width, int height);
  // Unbinds whatever OSMesa context is current on this thread.
  void release_current();

  const GlFunctions& gl() const { return gl_; }
  // Largest width and height of a drawing buffer.
  int max_size() const { return max_size_; }
  // Renders are serialised: one OSMesa context is current at a time per process.
  std::mutex& mutex() { return mutex_; }
  const std::string& path() const { return path_; }

 private:
  OsmesaLibrary();
  void resolve_gl();

  using CreateContextExt = void* (*)(unsigned int, int, int, int, void*);
  using DestroyContext = void (*)(void*);
  using MakeCurrent = unsigned char (*)(void*, void*, unsigned int, int, int);
  using GetProcAddress = void (*(*)(const char*))();
  using GetIntegerv = void (*)(int, int*);

  void* handle_ = nullptr;
  std::string path_;
  CreateContextExt create_context_ext_ = nullptr;
  DestroyContext destroy_context_ = nullptr;
  MakeCurrent make_current_ = nullptr;
  GetProcAddress get_proc_address_ = nullptr;
  GetIntegerv get_integerv_ = nullptr;
  GlFunctions gl_;
  bool gl_resolved_ = false;
  int max_size_ = 4096;
  std::mutex mutex_;
};

// The other direction of the trap: libOSMesa and Mesa's libGLX share
// libglapi's per-thread dispatch, so once an OSMesa context was current, the
// GLX context current before (VTK's window) silently receives nothing until it
// is bound again (measured under Xvfb). This guard notes the thread's GLX
// binding when libGL is in the process (found with dlsym, nothing linked) and
// binds it again, through an unbind, when it goes out of scope.
class GlxBindingGuard {
 public:
  GlxBindingGuard();
  ~GlxBindingGuard();
  GlxBindingGuard(const GlxBindingGuard&) = delete;
  GlxBindingGuard& operator=(const GlxBindingGuard&) = delete;

 private:
  using MakeContextCurrent = int (*)(void*, unsigned long, unsigned long, void*);
  MakeContextCurrent make_context_current_ = nullptr;
  void* display_ = nullptr;
  unsigned long draw_ = 0, read_ = 0;
  void* context_ = nullptr;
};

}  // namespace gengrasp::render::osmesa_internal
