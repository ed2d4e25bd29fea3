// Headless backend: draws a Scene through a Camera into an RGBA image with
// OpenGL on OSMesa (llvmpipe), with no X server and no DISPLAY.
//
// Opaque meshes first (depth-tested, Lambert lighting from a light fixed to the
// camera), then points and lines, then translucent triangles of every mesh
// sorted back to front, then text labels on top. Anti-aliasing by drawing at
// `supersample` times the size and averaging blocks. Same inputs, same pixels:
// nothing depends on time, threads or memory addresses.
//
// libOSMesa is loaded with dlopen at first use and every GL function taken from
// OSMesaGetProcAddress (see osmesa_library.h), so this works in a process that
// also links libGL (VTK); a GLX context current on the calling thread is bound
// again after each render, so that it keeps drawing too. Renders are
// serialised process-wide. It sets LP_NUM_THREADS=2 unless already set.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "render/image/image.h"
#include "render/scene/camera.h"
#include "render/scene/draw_list.h"
#include "render/scene/lighting.h"
#include "render/scene/scene.h"

namespace gengrasp::render {

struct OsmesaParams {
  int supersample = 2;  // 1..4; rendered at supersample x size, averaged down
  Lighting lighting;
  FlattenParams flatten;
};

class OsmesaRenderer {
 public:
  // Throws std::runtime_error when libOSMesa cannot be loaded or a context made.
  explicit OsmesaRenderer(const OsmesaParams& params = {});
  ~OsmesaRenderer();
  OsmesaRenderer(const OsmesaRenderer&) = delete;
  OsmesaRenderer& operator=(const OsmesaRenderer&) = delete;

  // Image of camera.width x camera.height. Throws InputError for a camera of
  // a size outside 1..max_image_size().
  Image render(const Scene& scene, const Camera& camera);
  Image render(const DrawList& list, const Color& background, const Camera& camera);

  int max_image_size() const;
  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Compatibility Profile) Mesa 22.3.6".
  std::string gl_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when libOSMesa can be loaded here; otherwise false and `why` says why.
bool osmesa_available(std::string* why = nullptr);

// Renders `scene` and writes the PNG at `path` (one renderer per call).
void render_png(const Scene& scene, const Camera& camera, const std::string& path,
                const OsmesaParams& params = {});

}  // namespace gengrasp::render
