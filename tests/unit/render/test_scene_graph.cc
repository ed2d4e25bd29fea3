// Scene graph: flattening, layers, equality, primitives and the camera.
#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/common/error.h"
#include "render/builders/test_scenes.h"
#include "render/scene/camera.h"
#include "render/scene/draw_list.h"
#include "render/scene/primitives.h"
#include "render/scene/scene.h"
#include "render/text/bitmap_font.h"

using namespace gengrasp;
using namespace gengrasp::render;

namespace {

Pose translation(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// Signed volume of a closed mesh (divergence theorem): positive when the
// triangles wind counter-clockwise seen from outside.
double signed_volume(const DisplayMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].cast<double>().dot(
             m.vertices[t[1]].cast<double>().cross(m.vertices[t[2]].cast<double>())) / 6.0;
  return v;
}

}  // namespace

TEST(SceneGraph, FlattenComposesPosesDownTheTree) {
  Scene scene;
  Node hand("hand", translation(1, 0, 0));
  Node link("link", translation(0, 2, 0));
  PointSet p;
  p.positions = {{0, 0, 3}};
  link.add(p);
  hand.add_child(std::move(link));
  scene.root.add_child(std::move(hand));
  const DrawList list = flatten(scene);
  ASSERT_EQ(list.points.size(), 1u);
  EXPECT_EQ(list.points[0].node, "world/hand/link");
  EXPECT_TRUE(list.points[0].p_W[0].isApprox(Eigen::Vector3f(1, 2, 3)));
  ASSERT_NE(scene.root.find("hand/link"), nullptr);
  EXPECT_EQ(scene.root.find("hand/nope"), nullptr);
}

TEST(SceneGraph, HiddenLayerHidesNodesThatInheritIt) {
  Scene scene = make_test_scene();
  const auto layers = scene.layers();
  EXPECT_EQ(layers, (std::vector<std::string>{"grid", "points"}));
  const std::size_t all_points = flatten(scene).points.size();
  const std::size_t all_lines = flatten(scene).lines.size();
  scene.set_layer_visible("points", false);
  EXPECT_FALSE(scene.layer_visible("points"));
  EXPECT_EQ(flatten(scene).points.size(), all_points - 1);
  EXPECT_EQ(flatten(scene).lines.size(), all_lines);
  scene.set_layer_visible("points", true);
  EXPECT_EQ(flatten(scene).points.size(), all_points);

  // A child without a layer of its own follows its parent's.
  Scene s;
  Node parent("p", Pose::Identity(), "hidden");
  parent.add_child(Node("c")).add(make_box({1, 1, 1}));
  s.root.add_child(std::move(parent));
  s.set_layer_visible("hidden", false);
  EXPECT_TRUE(flatten(s).meshes.empty());
}

TEST(SceneGraph, EqualityNoticesColourAndPoseChanges) {
  const Scene a = make_test_scene();
  Scene b = make_test_scene();
  EXPECT_EQ(a, b);
  std::get<DisplayMesh>(b.root.find("sphere")->geometry[0]).color = colors::kOrange;
  EXPECT_FALSE(a == b);
  Scene c = make_test_scene();
  c.root.find("box")->X_PN.translation().x() += 1e-3;
  EXPECT_FALSE(a == c);
}

TEST(SceneGraph, ArrowsAndFramesBecomeMeshesWithFrameColours) {
  Scene scene;
  scene.root.add_child(Node("f", translation(0, 0, 1))).add(CoordinateFrame{0.2});
  const DrawList list = flatten(scene);
  ASSERT_EQ(list.meshes.size(), 1u);
  const DrawMesh& m = list.meshes[0];
  // The x axis reaches x = 0.2 in red; everything sits around z = 1.
  float max_x = -1;
  Color at_max;
  for (std::size_t i = 0; i < m.p_W.size(); ++i)
    if (m.p_W[i].x() > max_x) {
      max_x = m.p_W[i].x();
      at_max = m.colors[i];
    }
  EXPECT_NEAR(max_x, 0.2, 1e-5);
  EXPECT_EQ(at_max, colors::kRed);
  const Eigen::AlignedBox3d b = bounds(list);
  EXPECT_NEAR(b.max().z(), 1.2, 1e-5);
  EXPECT_GT(b.min().z(), 0.95);
}

TEST(Primitives, ClosedShapesHaveOutwardWindingAndTheirVolume) {
  constexpr double kPi = 3.14159265358979323846;
  EXPECT_NEAR(signed_volume(make_box({0.1, 0.2, 0.3})), 0.006, 1e-9);
  Tessellation fine{128, 64};
  EXPECT_NEAR(signed_volume(make_sphere(0.5, colors::kGrey, fine)), 4.0 / 3 * kPi * 0.125, 2e-3);
  EXPECT_NEAR(signed_volume(make_cylinder(0.5, 2.0, colors::kGrey, fine)), kPi * 0.25 * 2.0, 3e-3);
  EXPECT_NEAR(signed_volume(make_capsule(0.5, 1.0, colors::kGrey, fine)),
              kPi * 0.25 * 1.0 + 4.0 / 3 * kPi * 0.125, 4e-3);
  EXPECT_NEAR(signed_volume(make_cone(0.5, 3.0, colors::kGrey, fine)), kPi * 0.25, 2e-3);
  for (const DisplayMesh& m : {make_box({1, 1, 1}), make_sphere(1), make_capsule(1, 1)}) {
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    for (const auto& n : m.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  }
}

TEST(Primitives, ComputedNormalsPointOutwards) {
  DisplayMesh box = make_box({1, 1, 1});
  box.normals.clear();
  const auto n = compute_vertex_normals(box);
  for (std::size_t i = 0; i < n.size(); ++i) EXPECT_GT(n[i].dot(box.vertices[i]), 0.0f);
}

TEST(Camera, FitSeesTheWholeBoundsAndProjectsTheCentreToTheMiddle) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, 0), Eigen::Vector3d(1, 2, 1));
  FitCameraParams p;
  p.width = 400;
  p.height = 200;
  const Camera c = fit_camera(box, p);
  const Eigen::Vector3d centre = project_to_pixel(c, box.center());
  EXPECT_NEAR(centre.x(), 200, 1e-6);
  EXPECT_NEAR(centre.y(), 100, 1e-6);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d px =
        project_to_pixel(c, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    EXPECT_GT(px.x(), 0);
    EXPECT_LT(px.x(), 400);
    EXPECT_GT(px.y(), 0);
    EXPECT_LT(px.y(), 200);
  }
  const auto [n, f] = clip_range(c, box);
  EXPECT_GT(n, 0);
  EXPECT_GT(f, (c.from - box.center()).norm());
}

TEST(Camera, WorldUpIsImageUp) {
  Camera c;
  c.from = {2, 0, 0};
  c.at = {0, 0, 0};
  const Eigen::Vector3d top = project_to_pixel(c, {0, 0, 0.5});
  const Eigen::Vector3d left = project_to_pixel(c, {0, -0.5, 0});  // camera on +x: -y is left
  EXPECT_LT(top.y(), c.height / 2.0);
  EXPECT_LT(left.x(), c.width / 2.0);
}

TEST(Camera, ParsesSizeAndViewAndRejectsBadInput) {
  EXPECT_EQ(parse_image_size("800x600", "--size"), (std::pair<int, int>{800, 600}));
  EXPECT_THROW_MESSAGE(parse_image_size("800", "--size"), InputError, "is not WxH");
  EXPECT_THROW_MESSAGE(parse_image_size("8x600", "--size"), InputError, "within 16..8192 pixels");
  EXPECT_THROW_MESSAGE(parse_image_size("axb", "--size"), InputError, "is not WxH");
  Camera c;
  parse_camera_view("1,2,3,0,0,0.5", "--camera", c);
  EXPECT_EQ(c.from, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.at, Eigen::Vector3d(0, 0, 0.5));
  EXPECT_THROW_MESSAGE(parse_camera_view("1,2,3,0,0", "--camera", c), InputError, "expected from_x");
  EXPECT_THROW_MESSAGE(parse_camera_view("1,1,1,1,1,1", "--camera", c), InputError, "the same point");
  EXPECT_EQ(c.up, Eigen::Vector3d(0, 0, 1));  // six numbers keep the up vector
  parse_camera_view("1,2,3,0,0,0.5,0,-2,0", "--camera", c);  // a camera-frame scan: -y is up
  EXPECT_EQ(c.up, Eigen::Vector3d(0, -1, 0));
  EXPECT_THROW_MESSAGE(parse_camera_view("1,2,3,0,0,0.5,0,0,0", "--camera", c), InputError, "must not be zero");
  EXPECT_THROW_MESSAGE(parse_camera_view("0,0,1,0,0,0,0,0,3", "--camera", c), InputError, "along the line of sight");
  EXPECT_THROW_MESSAGE(parse_camera_view("1,2,3,0,0,0.5,0,1", "--camera", c), InputError, "expected from_x");
  // The viewer's `c` prints what --camera reads back.
  Camera d;
  d.from = Eigen::Vector3d(0.61234, -0.2, 0.45);
  d.at = Eigen::Vector3d(0, 0.01, 0.05);
  d.up = Eigen::Vector3d(0, -2, 0);
  Camera back;
  parse_camera_view(camera_view_text(d), "--camera", back);
  EXPECT_NEAR((back.from - d.from).norm(), 0, 1e-4);
  EXPECT_NEAR((back.at - d.at).norm(), 0, 1e-4);
  EXPECT_NEAR((back.up - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-4);
  try {
    parse_camera_view("1,2,x,0,0,0", "--camera", c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--camera"), std::string::npos);
  }
}

TEST(BitmapFont, GlyphsAreDistinctAndLaidOutLeftToRight) {
  // Every printable character but the space lights some pixel, and no two are alike.
  std::vector<std::string> seen;
  for (char c = 33; c < 127; ++c) {
    std::string bits;
    for (int r = 0; r < kGlyphHeight + kGlyphDescent; ++r)
      for (int col = 0; col < kGlyphWidth; ++col) bits += glyph_pixel(c, col, r) ? '#' : '.';
    EXPECT_NE(bits.find('#'), std::string::npos) << c;
    for (const auto& s : seen) EXPECT_NE(s, bits) << c;
    seen.push_back(bits);
  }
  EXPECT_TRUE(layout_text(" ").empty());
  EXPECT_EQ(text_width("ab"), 11);
  // g, j, p, q and y reach below the baseline (so g does not read as 9); nothing else does.
  for (char c = 33; c < 127; ++c) {
    int below = 0;
    for (const TextCell& cell : layout_text(std::string(1, c))) below += cell.y < 0;
    EXPECT_EQ(below > 0, std::string("gjpqy").find(c) != std::string::npos) << c;
  }
  for (const TextCell& cell : layout_text("I")) EXPECT_LT(cell.x, kGlyphWidth);
  for (const TextCell& cell : layout_text(".I")) EXPECT_TRUE(cell.x < 5 || cell.x >= 6);
  // A non-ASCII byte draws as '?'.
  EXPECT_EQ(layout_text("\x80").size(), layout_text("?").size());
}
