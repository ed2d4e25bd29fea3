// Golden images for the unit tests: a picture rendered headless (OSMesa) and
// compared with screenshots/NAME.png within the comparison's tolerance.
// Refresh after an intended change: GENGRASP_UPDATE_GOLDENS=1 and the test
// (look at the image before committing). On a mismatch the actual and diff
// images are written to render_snapshots/ of the working directory.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "render/builders/picture.h"
#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"

namespace gengrasp::testing {

inline std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(GENGRASP_SOURCE_DIR) / "screenshots" / (name + ".png");
}

inline bool updating_goldens() {
  const char* env = std::getenv("GENGRASP_UPDATE_GOLDENS");
  return env && std::string(env) == "1";
}

// `pic` framed at width x height with its legend, rendered off-screen.
inline render::Image render_picture(const render::Picture& pic, int width, int height) {
  unsetenv("DISPLAY");
  const render::Camera camera = render::frame_picture(pic, width, height);
  render::OsmesaRenderer renderer;
  return renderer.render(render::scene_with_legend(pic, camera), camera);
}

inline void expect_matches_golden(const render::Image& image, const std::string& name) {
  namespace fs = std::filesystem;
  if (updating_goldens()) {
    render::write_png(image, golden_path(name).string());
    std::cout << "updated golden " << golden_path(name) << "\n";
    return;
  }
  ASSERT_TRUE(fs::exists(golden_path(name))) << golden_path(name) << " is missing; create it with GENGRASP_UPDATE_GOLDENS=1";
  const fs::path dir = fs::current_path() / "render_snapshots";
  fs::create_directories(dir);
  const fs::path actual = dir / (name + ".actual.png"), diff = dir / (name + ".diff.png");
  fs::remove(diff);
  render::write_png(image, actual.string());
  const render::ImageCompareResult r = render::compare_images(actual.string(), golden_path(name).string(), {}, diff.string());
  if (r.passed) fs::remove(actual);
  EXPECT_TRUE(r.passed) << r.message << "\n(actual and diff in " << dir << ")";
}

}  // namespace gengrasp::testing
