// Internal to the OSMesa backend: draws a DrawList into the current GL context
// (fixed-function OpenGL of a compatibility profile, client-side arrays).
#pragma once

#include "render/osmesa/gl_functions.h"
#include "render/scene/camera.h"
#include "render/scene/draw_list.h"
#include "render/scene/lighting.h"

namespace gengrasp::render::osmesa_internal {

struct GlDrawParams {
  int scale = 1;  // render-target pixels per output pixel (supersampling)
  Lighting lighting;
};

// Clears to `background` and draws `list` as `camera` sees it into a target of
// camera.width * scale x camera.height * scale pixels. Throws std::runtime_error
// when GL reports an error.
void draw_gl(const GlFunctions& gl, const DrawList& list, const Color& background,
             const Camera& camera, const GlDrawParams& params);

}  // namespace gengrasp::render::osmesa_internal
