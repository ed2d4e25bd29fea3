#include "render/osmesa/osmesa_renderer.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/common/error.h"
#include "render/image/png_io.h"
#include "render/osmesa/gl_draw.h"
#include "render/osmesa/osmesa_library.h"

// Constants only (GL_RENDERER, GL_VERSION).
#include <GL/gl.h>

namespace gengrasp::render {

using osmesa_internal::OsmesaLibrary;

struct OsmesaRenderer::Impl {
  OsmesaParams params;
  OsmesaLibrary& library = OsmesaLibrary::instance();
  void* context = nullptr;
  std::vector<std::uint8_t> buffer;  // the render target, rows from the bottom
  std::string description;
};

namespace {

// Averages scale x scale blocks of the bottom-up RGBA target into a top-down image.
Image downsample(const std::vector<std::uint8_t>& target, int width, int height, int scale) {
  Image out(width, height);
  const int tw = width * scale, th = height * scale;
  const int n = scale * scale;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int sy = 0; sy < scale; ++sy) {
        const std::size_t row = static_cast<std::size_t>(th - 1 - (y * scale + sy));
        for (int sx = 0; sx < scale; ++sx) {
          const std::uint8_t* p = &target[(row * tw + static_cast<std::size_t>(x * scale + sx)) * 4];
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      std::uint8_t* o = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) o[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
      o[3] = 255;
    }
  }
  return out;
}

}  // namespace

OsmesaRenderer::OsmesaRenderer(const OsmesaParams& params) : impl_(std::make_unique<Impl>()) {
  impl_->params = params;
  impl_->params.supersample = std::clamp(params.supersample, 1, 4);
  auto& lib = impl_->library;
  std::lock_guard<std::mutex> lock(lib.mutex());
  const osmesa_internal::GlxBindingGuard glx_binding;
  impl_->context = lib.create_context();
  if (!impl_->context) throw std::runtime_error(lib.path() + ": OSMesaCreateContextExt failed");
  // Bind once to check the context works and to learn what it is.
  impl_->buffer.assign(16 * 16 * 4, 0);
  if (!lib.make_current(impl_->context, impl_->buffer.data(), 16, 16)) {
    lib.destroy_context(impl_->context);
    throw std::runtime_error(lib.path() + ": OSMesaMakeCurrent failed");
  }
  const auto* renderer = lib.gl().GetString(GL_RENDERER);
  const auto* version = lib.gl().GetString(GL_VERSION);
  impl_->description = std::string(renderer ? reinterpret_cast<const char*>(renderer) : "?") +
                       ", " + (version ? reinterpret_cast<const char*>(version) : "?");
  lib.release_current();
}

OsmesaRenderer::~OsmesaRenderer() {
  std::lock_guard<std::mutex> lock(impl_->library.mutex());
  const osmesa_internal::GlxBindingGuard glx_binding;
  impl_->library.destroy_context(impl_->context);
}

int OsmesaRenderer::max_image_size() const { return impl_->library.max_size(); }

std::string OsmesaRenderer::gl_description() const { return impl_->description; }

Image OsmesaRenderer::render(const Scene& scene, const Camera& camera) {
  return render(flatten(scene, impl_->params.flatten), scene.background, camera);
}

Image OsmesaRenderer::render(const DrawList& list, const Color& background, const Camera& camera) {
  const int max = max_image_size();
  if (camera.width < 1 || camera.height < 1 || camera.width > max || camera.height > max)
    throw InputError("camera", "image size " + std::to_string(camera.width) + "x" +
                                   std::to_string(camera.height) + " is outside 1.." +
                                   std::to_string(max));
  int scale = impl_->params.supersample;
  while (scale > 1 && (camera.width * scale > max || camera.height * scale > max)) --scale;
  const int tw = camera.width * scale, th = camera.height * scale;
  auto& lib = impl_->library;
  std::lock_guard<std::mutex> lock(lib.mutex());
  const osmesa_internal::GlxBindingGuard glx_binding;  // restored after the release below
  impl_->buffer.assign(static_cast<std::size_t>(tw) * th * 4, 0);
  if (!lib.make_current(impl_->context, impl_->buffer.data(), tw, th))
    throw std::runtime_error(lib.path() + ": OSMesaMakeCurrent failed for " + std::to_string(tw) +
                             "x" + std::to_string(th));
  // Release the context whatever happens, so no other GL user on this thread
  // inherits it.
  struct Release {
    OsmesaLibrary& lib;
    ~Release() { lib.release_current(); }
  } release{lib};
  osmesa_internal::GlDrawParams draw_params;
  draw_params.scale = scale;
  draw_params.lighting = impl_->params.lighting;
  osmesa_internal::draw_gl(lib.gl(), list, background, camera, draw_params);
  return downsample(impl_->buffer, camera.width, camera.height, scale);
}

bool osmesa_available(std::string* why) {
  try {
    OsmesaLibrary::instance();
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

void render_png(const Scene& scene, const Camera& camera, const std::string& path,
                const OsmesaParams& params) {
  OsmesaRenderer renderer(params);
  write_png(renderer.render(scene, camera), path);
}

}  // namespace gengrasp::render
