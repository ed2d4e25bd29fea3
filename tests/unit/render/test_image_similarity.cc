// The loose likeness of two renderers' pictures (render/image/image_similarity.h):
// it accepts small differences of rasterisation and refuses blank pictures,
// moved objects and changed colours.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/builders/test_scenes.h"
#include "render/image/image_similarity.h"
#include "render/osmesa/osmesa_renderer.h"

using namespace gengrasp::render;

namespace {

Image render(const Scene& scene, const Camera& camera, int supersample = 2) {
  unsetenv("DISPLAY");
  OsmesaParams p;
  p.supersample = supersample;
  OsmesaRenderer renderer(p);
  return renderer.render(scene, camera);
}

// `image` moved right by dx pixels, the background filling in.
Image shifted(const Image& image, int dx) {
  Image out = image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int sx = x - dx;
      const std::uint8_t* s = sx >= 0 ? image.pixel(sx, y) : image.pixel(0, 0);
      std::copy(s, s + 4, out.pixel(x, y));
    }
  return out;
}

}  // namespace

TEST(ImageSimilarity, AcceptsTheSameSceneDrawnOtherwise) {
  const Camera camera = test_scene_camera(320, 240);
  const Image a = render(make_test_scene(), camera, 2);
  const Image b = render(make_test_scene(), camera, 1);  // no anti-aliasing: other edges
  const Similarity s = compare_loosely(a, b);
  EXPECT_TRUE(s.alike) << s.summary;
  EXPECT_GT(s.overlap, 0.9);
  EXPECT_TRUE(compare_loosely(a, a).alike);
}

TEST(ImageSimilarity, RefusesBlankMovedAndRecolouredPictures) {
  const Camera camera = test_scene_camera(320, 240);
  const Image a = render(make_test_scene(), camera);
  Scene empty;
  const Similarity blank = compare_loosely(a, render(empty, camera));
  EXPECT_FALSE(blank.alike) << blank.summary;
  const Similarity moved = compare_loosely(a, shifted(a, 40));
  EXPECT_FALSE(moved.alike) << moved.summary;
  Scene recoloured = make_test_scene();
  for (Geometry& g : recoloured.root.find("sphere")->geometry) std::get<DisplayMesh>(g).color = colors::kBlue;
  for (Geometry& g : recoloured.root.find("box")->geometry) std::get<DisplayMesh>(g).color = colors::kRed;
  const Similarity colour = compare_loosely(a, render(recoloured, camera));
  EXPECT_FALSE(colour.alike) << colour.summary;
  EXPECT_GT(colour.overlap, 0.9) << "same places: the colours alone must tell";
  const Similarity other_size = compare_loosely(a, render(make_test_scene(), test_scene_camera(160, 120)));
  EXPECT_FALSE(other_size.same_size);
  EXPECT_FALSE(other_size.alike);
}
