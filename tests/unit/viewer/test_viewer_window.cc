// The interactive viewer in a real X window, on an Xvfb server of the test's own
// (skipped where Xvfb is not installed), beside the headless OSMesa backend in
// the same process (issue 9's GL trap, both ways):
//   - the window shows the scene: not blank, and loosely alike the headless
//     picture of the same scene and camera (render/image/image_similarity.h),
//     both as VTK reads its buffer back and as the X server holds the screen;
//   - OSMesa renders the same pixels with the window open, and the window still
//     draws after OSMesa rendered;
//   - keys toggle layers, show the help, quit; a pick names the node.
// On failure the pictures are written to viewer_window/ of the working directory.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "../expect_error.h"
#include "render/builders/test_scenes.h"
#include "render/image/image_similarity.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"
#include "render/viewer/viewer.h"
#include "../xvfb.h"

using namespace gengrasp;
using namespace gengrasp::render;
namespace fs = std::filesystem;

namespace {

fs::path output_dir() {
  const fs::path dir = fs::current_path() / "viewer_window";
  fs::create_directories(dir);
  return dir;
}

void save(const Image& image, const std::string& name) { write_png(image, (output_dir() / name).string()); }

// Fraction of pixels of two images of one size that are not the same.
double differing_fraction(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4)
    n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
  return static_cast<double>(n) / (a.rgba.size() / 4);
}

class ViewerWindow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!gengrasp::testing::xvfb_installed()) return;
    fb_dir_ = new fs::path(fs::temp_directory_path() / ("gg_viewer_fb_" + std::to_string(getpid())));
    server_ = new gengrasp::testing::Xvfb(*fb_dir_, 800, 600);
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
    if (fb_dir_) fs::remove_all(*fb_dir_);
    delete fb_dir_;
    fb_dir_ = nullptr;
  }
  void SetUp() override {
    if (!gengrasp::testing::xvfb_installed()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb)";
    ASSERT_TRUE(server_ && !server_->display().empty()) << "Xvfb did not start";
    setenv("DISPLAY", server_->display().c_str(), 1);
    std::string why;
    ASSERT_TRUE(display_available(&why)) << why;
  }
  static gengrasp::testing::Xvfb* server_;
  static fs::path* fb_dir_;
};

gengrasp::testing::Xvfb* ViewerWindow::server_ = nullptr;
fs::path* ViewerWindow::fb_dir_ = nullptr;

}  // namespace

TEST(ViewerNoDisplay, SaysWhyWithoutAnXServer) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  std::string why;
  EXPECT_FALSE(display_available(&why));
  EXPECT_NE(why.find("DISPLAY"), std::string::npos) << why;
  EXPECT_THROW_MESSAGE(Viewer{}, std::runtime_error, "cannot open a window");
  if (saved) setenv("DISPLAY", keep.c_str(), 1);
}

TEST_F(ViewerWindow, ShowsTheSceneLikeTheHeadlessBackend) {
  const Scene scene = make_test_scene();
  const Camera camera = test_scene_camera(320, 240);
  OsmesaRenderer headless;
  const Image before = headless.render(scene, camera);

  const auto t0 = std::chrono::steady_clock::now();
  Viewer viewer;
  viewer.set_scene(scene);
  viewer.set_camera(camera);
  const Image window = viewer.grab();
  const double open_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("viewer open and first frame: %.2f s\n", open_s);
  ASSERT_EQ(window.width, 320);
  ASSERT_EQ(window.height, 240);

  const Similarity s = compare_loosely(window, before);
  std::printf("window vs headless: %s\n", s.summary.c_str());
  if (!s.alike) {
    save(window, "window.png");
    save(before, "headless.png");
  }
  EXPECT_TRUE(s.alike) << s.summary;
  EXPECT_GT(foreground_fraction(window), 0.1) << "the window is (nearly) blank";
  // The measure tells another scene from this one.
  EXPECT_FALSE(compare_loosely(window, headless.render(make_translucency_scene(), camera)).alike);

  // The X server's own copy of the screen (no window manager: the window is at 0, 0).
  viewer.run(0.3);
  const Image screen = server_->read_screen(0, 0, 320, 240);
  ASSERT_EQ(screen.width, 320) << "cannot read Xvfb's framebuffer";
  const Similarity on_screen = compare_loosely(screen, before);
  std::printf("X framebuffer vs headless: %s\n", on_screen.summary.c_str());
  if (!on_screen.alike) save(screen, "screen.png");
  EXPECT_TRUE(on_screen.alike) << on_screen.summary;

  // Both backends in one process: OSMesa draws the same pixels with the window
  // open, and the window keeps drawing after OSMesa rendered.
  const Image after = headless.render(scene, camera);
  EXPECT_TRUE(after == before) << "the OSMesa picture changed once a VTK window was open";
  const Image again = viewer.grab();
  const Similarity s2 = compare_loosely(again, window);
  if (!s2.alike) save(again, "window_after_osmesa.png");
  EXPECT_TRUE(s2.alike) << "the window after an OSMesa render: " << s2.summary;
}

TEST_F(ViewerWindow, NumberKeysHideLayersAndHelpAndQuitWork) {
  Viewer viewer;
  viewer.set_scene(make_test_scene());
  viewer.set_camera(test_scene_camera(320, 240));
  const Image all = viewer.grab();
  viewer.press_key({"2"});  // layer 2: the ring of points
  EXPECT_FALSE(viewer.scene().layer_visible("points"));
  const Image without_points = viewer.grab();
  EXPECT_FALSE(all == without_points);
  EXPECT_LT(foreground_fraction(without_points), foreground_fraction(all));
  viewer.press_key({"0"});
  EXPECT_TRUE(viewer.scene().layer_visible("points"));

  viewer.press_key({"h"});
  EXPECT_TRUE(viewer.help_visible());
  const Image with_help = viewer.grab();
  EXPECT_GT(differing_fraction(with_help, all), 0.05) << "the help does not show";
  viewer.press_key({"h"});
  EXPECT_FALSE(viewer.help_visible());

  // 'c' prints the view as --camera takes it; rendered headless it is the window's camera.
  ::testing::internal::CaptureStdout();
  viewer.press_key({"c"});
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(printed.rfind("--camera ", 0), 0u) << printed;
  Camera back = viewer.camera();
  back.from = back.at = Eigen::Vector3d::Zero();
  render::parse_camera_view(printed.substr(9, printed.find('\n') - 9), "c", back);
  EXPECT_NEAR((back.from - viewer.camera().from).norm(), 0, 1e-3);
  EXPECT_NEAR((back.at - viewer.camera().at).norm(), 0, 1e-3);
  EXPECT_NEAR((back.up - viewer.camera().up.normalized()).norm(), 0, 1e-3);

  // An app's handler sees keys first; 'p' (PCL: all actors as points) is kept from PCL.
  int seen = 0;
  viewer.set_key_handler([&seen](const KeyEvent& e, Viewer&) {
    if (e.key != "n") return KeyAction::kIgnored;
    ++seen;
    return KeyAction::kHandled;
  });
  viewer.press_key({"n"});
  viewer.press_key({"p"});
  EXPECT_EQ(seen, 1);
  EXPECT_FALSE(viewer.quitting());
  viewer.press_key({"q"});
  EXPECT_TRUE(viewer.quitting());
  const auto t0 = std::chrono::steady_clock::now();
  viewer.run();  // returns at once: quit was asked for
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

TEST_F(ViewerWindow, APickReportsThePointAndTheNearestNode) {
  Viewer viewer(ViewerOptions{"pick test", {}, {}, false});
  const Scene scene = make_test_scene();
  const Camera camera = test_scene_camera(320, 240);
  viewer.set_scene(scene);
  viewer.set_camera(camera);
  std::optional<PickEvent> handled;
  viewer.set_pick_handler([&handled](const PickEvent& p, Viewer&) { handled = p; });
  // The pixel where the red sphere's centre projects.
  const Eigen::Vector3d px = project_to_pixel(camera, Eigen::Vector3d(-0.09, 0.08, 0.06));
  const std::optional<PickEvent> pick = viewer.pick_at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  ASSERT_TRUE(pick);
  EXPECT_EQ(pick->node, "world/sphere");
  EXPECT_LT((pick->p_W - Eigen::Vector3d(-0.09, 0.08, 0.06)).norm(), 0.065);  // on the sphere
  ASSERT_TRUE(handled);
  EXPECT_EQ(handled->node, "world/sphere");
}
