// Snapshot tests of the headless OSMesa backend against screenshots/*.png.
//
// Refresh the goldens after an intended change of the pictures:
//   GENGRASP_UPDATE_GOLDENS=1 build-render/tests/gengrasp_render_tests --gtest_filter='Snapshot.*'
// which writes screenshots/<name>.png in the source tree (look at them before
// committing). On a mismatch the test writes <name>.actual.png and
// <name>.diff.png into render_snapshots/ of its working directory (build/tests).
// These tests need no display: DISPLAY is removed before anything renders.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "render/builders/hand_builder.h"
#include "render/builders/test_scenes.h"
#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"
#include "render/scene/primitives.h"
#include "../common/shared_data.h"
#include "../golden_image.h"

using namespace gengrasp;
using namespace gengrasp::render;
namespace fs = std::filesystem;
using gengrasp::testing::compare_with_golden;
using gengrasp::testing::expect_matches_golden;
using gengrasp::testing::golden_path;
using gengrasp::testing::snapshot_dir;
using gengrasp::testing::updating_goldens;

namespace {

Image render_headless(const Scene& scene, const Camera& camera) {
  unsetenv("DISPLAY");
  OsmesaRenderer renderer;
  return renderer.render(scene, camera);
}

// Fraction of pixels that differ from the background colour.
double non_background_fraction(const Image& image) {
  const std::uint8_t* bg = image.pixel(0, 0);
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) ++n;
    }
  return static_cast<double>(n) / (static_cast<double>(image.width) * image.height);
}

}  // namespace

TEST(Snapshot, TestScene) {
  const Image image = render_headless(make_test_scene(), test_scene_camera());
  EXPECT_GT(non_background_fraction(image), 0.1);
  expect_matches_golden(image, "scene_test");
}

TEST(Snapshot, Translucency) {
  expect_matches_golden(render_headless(make_translucency_scene(), test_scene_camera()),
                        "scene_translucency");
}

TEST(Snapshot, HiddenLayers) {
  Scene scene = make_test_scene();
  scene.set_layer_visible("grid", false);
  scene.set_layer_visible("points", false);
  expect_matches_golden(render_headless(scene, test_scene_camera()), "scene_test_layers_hidden");
}

// The shared Allegro hand, fingers bent by forward kinematics: a node per link.
TEST(Snapshot, AllegroHand) {
  const std::string urdf =
      testdata::shared_path(testdata::kAllegroUrdf);
  if (!fs::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  const HandModel model = load_hand(urdf);
  Eigen::VectorXd q = reference_configuration(model);
  q[model.dof_index("joint_1.0")] = 0.9;
  q[model.dof_index("joint_2.0")] = 0.7;
  q[model.dof_index("joint_13.0")] = 0.8;
  HandWorkspace ws = make_workspace(model);
  forward_kinematics(model, Pose::Identity(), q, ws);
  HandStyle style;
  style.colour_by_link = true;
  Scene scene;
  scene.root.add_child(make_hand_node(model, ws, Pose::Identity(), style));
  const Node* hand = scene.root.find(model.name());
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->children.size(), static_cast<std::size_t>(model.num_links()));
  ASSERT_NE(scene.root.find(model.name() + "/link_2.0"), nullptr);
  FitCameraParams fit;
  fit.width = 320;
  fit.height = 240;
  fit.margin = 1.0;
  fit.view_direction = {0.7, -0.55, 0.45};  // the bent index finger and thumb in profile
  expect_matches_golden(render_headless(scene, fit_camera(scene_bounds(scene), fit)),
                        "hand_allegro");
}

// The comparison must catch a change of colour and a change of pose.
TEST(Snapshot, FailsWhenAColourOrAPoseChanges) {
  if (updating_goldens()) GTEST_SKIP() << "updating goldens";
  ASSERT_TRUE(fs::exists(golden_path("scene_test")));
  Scene recoloured = make_test_scene();
  std::get<render::DisplayMesh>(recoloured.root.find("sphere")->geometry[0]).color = colors::kYellow;
  const ImageCompareResult by_colour =
      compare_with_golden(render_headless(recoloured, test_scene_camera()), "scene_test", ".recoloured");
  EXPECT_TRUE(by_colour.loaded && by_colour.same_size);
  EXPECT_FALSE(by_colour.passed) << "a recoloured sphere still matches the golden";

  Scene moved = make_test_scene();
  moved.root.find("box")->X_PN.translation().y() += 0.02;
  const ImageCompareResult by_pose =
      compare_with_golden(render_headless(moved, test_scene_camera()), "scene_test", ".moved");
  EXPECT_FALSE(by_pose.passed) << "a box moved by 2 cm still matches the golden";
  // Only the failing comparisons leave files behind; these are expected, so tidy up.
  for (const char* tag : {".recoloured", ".moved"}) {
    fs::remove(snapshot_dir() / (std::string("scene_test") + tag + ".actual.png"));
    fs::remove(snapshot_dir() / (std::string("scene_test") + tag + ".diff.png"));
  }
}

TEST(Osmesa, SameInputsGiveTheSamePixels) {
  const Image a = render_headless(make_test_scene(), test_scene_camera(160, 120));
  const Image b = render_headless(make_test_scene(), test_scene_camera(160, 120));
  EXPECT_TRUE(a == b);
  OsmesaRenderer renderer;  // one renderer, used twice
  EXPECT_TRUE(renderer.render(make_test_scene(), test_scene_camera(160, 120)) == a);
  EXPECT_TRUE(renderer.render(make_test_scene(), test_scene_camera(160, 120)) == a);
}

// The trap of issue 9: libGL's gl* symbols are global in the process (as when
// VTK is linked); the OSMesa backend must still draw, and draw the same.
TEST(Osmesa, RendersBesideAGloballyLoadedLibGL) {
  void* libgl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!libgl) GTEST_SKIP() << "no libGL.so.1 here: " << dlerror();
  ASSERT_NE(dlsym(RTLD_DEFAULT, "glClear"), nullptr);
  const Image image = render_headless(make_test_scene(), test_scene_camera());
  EXPECT_GT(non_background_fraction(image), 0.1);
  if (!updating_goldens()) {
    const ImageCompareResult r = compare_with_golden(image, "scene_test", ".beside_libgl");
    EXPECT_TRUE(r.passed) << r.message;
  }
}

TEST(Osmesa, EmptySceneIsBackgroundAndBadSizeIsAnInputError) {
  Scene empty;
  empty.background = {0.0f, 0.5f, 1.0f};
  Camera camera;
  camera.width = 64;
  camera.height = 32;
  const Image image = render_headless(empty, camera);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 32);
  EXPECT_EQ(non_background_fraction(image), 0.0);
  EXPECT_EQ(image.pixel(10, 10)[0], 0);
  EXPECT_EQ(image.pixel(10, 10)[1], 128);
  EXPECT_EQ(image.pixel(10, 10)[2], 255);
  camera.width = 0;
  OsmesaRenderer renderer;
  EXPECT_THROW_MESSAGE(renderer.render(empty, camera), InputError, "image size 0x32 is outside");
}

TEST(Osmesa, ImageIsTopDownAndLitFromTheCamera) {
  // A white quad filling the top half of the view: the top rows are bright.
  Scene scene;
  scene.background = colors::kBlack;
  scene.root.add_child(Node("slab", Pose::Identity())).add(make_box({0.01, 4.0, 2.0}, colors::kWhite));
  scene.root.find("slab")->X_PN.translation() = Eigen::Vector3d(0, 0, 1.0);
  Camera camera;
  camera.from = {3, 0, 0};
  camera.at = {0, 0, 0};
  camera.width = 40;
  camera.height = 40;
  const Image image = render_headless(scene, camera);
  EXPECT_GT(image.pixel(20, 5)[0], 200);  // facing the headlight: near full brightness
  EXPECT_EQ(image.pixel(20, 35)[0], 0);
}
