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

// Where a mismatch leaves NAME.actual.png and NAME.diff.png: render_snapshots/ of the working directory.
inline std::filesystem::path snapshot_dir() {
  const std::filesystem::path dir = std::filesystem::current_path() / "render_snapshots";
  std::filesystem::create_directories(dir);
  return dir;
}

// `image` against the golden `name`; the actual and diff images (NAME TAG.actual.png, .diff.png)
// are kept only when they differ.
inline render::ImageCompareResult compare_with_golden(const render::Image& image, const std::string& name,
                                                      const std::string& tag = "") {
  namespace fs = std::filesystem;
  const fs::path actual = snapshot_dir() / (name + tag + ".actual.png"), diff = snapshot_dir() / (name + tag + ".diff.png");
  fs::remove(diff);
  render::write_png(image, actual.string());
  render::ImageCompareResult r = render::compare_images(actual.string(), golden_path(name).string(), {}, diff.string());
  if (r.passed) fs::remove(actual);
  return r;
}

// Passes when `image` matches the golden `name` (or, with GENGRASP_UPDATE_GOLDENS=1, writes it).
inline void expect_matches_golden(const render::Image& image, const std::string& name) {
  if (updating_goldens()) {
    render::write_png(image, golden_path(name).string());
    std::cout << "updated golden " << golden_path(name) << "\n";
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(golden_path(name)))
      << golden_path(name) << " is missing; create it with GENGRASP_UPDATE_GOLDENS=1";
  const render::ImageCompareResult r = compare_with_golden(image, name);
  EXPECT_TRUE(r.passed) << r.message << "\n(actual and diff in " << snapshot_dir() << ")";
}

}  // namespace gengrasp::testing
