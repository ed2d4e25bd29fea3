// Both kinds of GL context in one process, as when the VTK window and the
// headless backend live in the same program (issue 9's trap, both ways):
// a GLX context on a private Xvfb server must keep drawing after OSMesa
// renders, and OSMesa must draw the same picture while libGL is loaded.
// libGL and libX11 are opened with dlopen here too, so that this test program
// links neither; the test is skipped where Xvfb or libGL is missing.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <string>

#include "../test_files.h"
#include "../xvfb.h"
#include "render/builders/test_scenes.h"
#include "render/osmesa/osmesa_renderer.h"

// Types and constants only, after Eigen (X11 defines macros Eigen refuses).
#include <GL/gl.h>
#include <GL/glx.h>

using namespace gengrasp::render;

namespace {

template <class F>
F sym(void* handle, const char* name) {
  return reinterpret_cast<F>(dlsym(handle, name));
}

struct Glx {
  void* libgl = nullptr;
  decltype(&XOpenDisplay) open_display = nullptr;
  decltype(&glXChooseFBConfig) choose_fb_config = nullptr;
  decltype(&glXCreatePbuffer) create_pbuffer = nullptr;
  decltype(&glXCreateNewContext) create_context = nullptr;
  decltype(&glXMakeContextCurrent) make_current = nullptr;
  decltype(&glClearColor) clear_color = nullptr;
  decltype(&glClear) clear = nullptr;
  decltype(&glFinish) finish = nullptr;
  decltype(&glReadPixels) read_pixels = nullptr;

  bool load() {
    void* x11 = dlopen("libX11.so.6", RTLD_NOW | RTLD_GLOBAL);
    libgl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
    if (!x11 || !libgl) return false;
    open_display = sym<decltype(open_display)>(x11, "XOpenDisplay");
    choose_fb_config = sym<decltype(choose_fb_config)>(libgl, "glXChooseFBConfig");
    create_pbuffer = sym<decltype(create_pbuffer)>(libgl, "glXCreatePbuffer");
    create_context = sym<decltype(create_context)>(libgl, "glXCreateNewContext");
    make_current = sym<decltype(make_current)>(libgl, "glXMakeContextCurrent");
    clear_color = sym<decltype(clear_color)>(libgl, "glClearColor");
    clear = sym<decltype(clear)>(libgl, "glClear");
    finish = sym<decltype(finish)>(libgl, "glFinish");
    read_pixels = sym<decltype(read_pixels)>(libgl, "glReadPixels");
    return open_display && choose_fb_config && create_pbuffer && create_context && make_current &&
           clear_color && clear && finish && read_pixels;
  }

  // Clears the current GLX drawable and reads one pixel back.
  std::array<int, 3> clear_and_read(float r, float g, float b) const {
    clear_color(r, g, b, 1.0f);
    clear(GL_COLOR_BUFFER_BIT);
    finish();
    unsigned char px[4] = {0, 0, 0, 0};
    read_pixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return {px[0], px[1], px[2]};
  }
};

}  // namespace

TEST(OsmesaBesideGlx, BothContextsKeepDrawingInOneProcess) {
  if (access("/usr/bin/Xvfb", X_OK) != 0) GTEST_SKIP() << "no Xvfb";
  Glx glx;
  if (!glx.load()) GTEST_SKIP() << "no libGL.so.1 / libX11.so.6";
  const gengrasp::test_files::TempDir screen("xvfb");
  const gengrasp::testing::Xvfb server(screen.path(), 64, 64);  // tests/unit/xvfb.h
  if (server.display().empty()) GTEST_SKIP() << "Xvfb did not start";
  OsmesaRenderer renderer;
  const Image alone = renderer.render(make_test_scene(), test_scene_camera(160, 120));
  Display* dpy = glx.open_display(server.display().c_str());
  ASSERT_NE(dpy, nullptr) << server.display();
  const int fb_attrs[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                          GLX_RED_SIZE,      8,               GLX_GREEN_SIZE,  8,
                          GLX_BLUE_SIZE,     8,               None};
  int count = 0;
  GLXFBConfig* configs = glx.choose_fb_config(dpy, 0, fb_attrs, &count);
  ASSERT_TRUE(configs && count > 0);
  const int pb_attrs[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, None};
  const GLXPbuffer pbuffer = glx.create_pbuffer(dpy, configs[0], pb_attrs);
  const GLXContext context = glx.create_context(dpy, configs[0], GLX_RGBA_TYPE, nullptr, True);
  ASSERT_TRUE(context);
  ASSERT_TRUE(glx.make_current(dpy, pbuffer, pbuffer, context));
  EXPECT_EQ(glx.clear_and_read(1, 0, 0), (std::array<int, 3>{255, 0, 0}));

  // OSMesa draws while the GLX context is current ...
  const Image image = renderer.render(make_test_scene(), test_scene_camera(160, 120));
  int differing = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) differing += image.pixel(x, y)[0] != image.pixel(0, 0)[0];
  EXPECT_GT(differing, image.width * image.height / 10) << "the OSMesa image is blank";
  // ... the same pixels as with no GLX context current ...
  EXPECT_TRUE(image == alone);
  // ... and the GLX context still receives its calls afterwards, unbound by nobody.
  EXPECT_EQ(glx.clear_and_read(0, 0, 1), (std::array<int, 3>{0, 0, 255}));
}
