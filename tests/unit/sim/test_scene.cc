#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/common/error.h"
#include "hardware/sim/objects/procedural_object.h"
#include "hardware/sim/objects/scene.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

// Expects an InputError whose message contains every fragment.
template <typename F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const auto& frag : fragments)
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what() << " lacks " << frag;
  }
}

// A folder with a mesh, a collision file of two pieces and a scene in the issue's form.
std::string issue_form_dir() {
  const std::string dir = test::temp_dir("scene_issue");
  std::filesystem::create_directories(dir + "/meshes");
  test::write_obj(dir + "/meshes/thing.obj", make_box_mesh({0.06, 0.06, 0.1}));
  TriangleMesh two = transform_mesh(make_pose(0, -0.015, 0, 1, 0, 0, 0), make_box_mesh({0.06, 0.03, 0.1}));
  append_mesh(two, transform_mesh(make_pose(0, 0.015, 0, 1, 0, 0, 0), make_box_mesh({0.06, 0.03, 0.1})));
  test::write_stl(dir + "/meshes/thing_vhacd.stl", two);
  test::write_text(dir + "/scene.json", R"({"object": {"mesh": "meshes/thing.obj", "collision": "meshes/thing_vhacd.stl",
    "mass": 0.118}, "pose": {"p": [0.01, 0.02, 0.05], "q": [1, 0, 0, 0]},
    "camera": {"look_from": [0.6, 0.0, 0.5], "look_at": [0, 0, 0.05]}, "seed": 7})");
  return dir;
}

}  // namespace

TEST(Scene, IssueFormWithRelativePaths) {
  const std::string dir = issue_form_dir();
  const Scene s = load_scene(dir + "/scene.json");
  EXPECT_EQ(s.object.mesh, std::filesystem::path(dir + "/meshes/thing.obj").lexically_normal().string());
  ASSERT_EQ(s.object.collision.size(), 1u);
  ASSERT_TRUE(s.object.mass.has_value());
  EXPECT_DOUBLE_EQ(*s.object.mass, 0.118);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_NEAR((s.X_WO.translation() - Eigen::Vector3d(0.01, 0.02, 0.05)).norm(), 0, 1e-12);
  ASSERT_EQ(s.cameras.size(), 1u);
  // The camera looks along +z of its optical frame, at the target.
  const Pose X_WC = s.cameras[0].X_WC();
  const Eigen::Vector3d forward = X_WC.rotation().col(2);
  EXPECT_NEAR(forward.dot((Eigen::Vector3d(0, 0, 0.05) - Eigen::Vector3d(0.6, 0, 0.5)).normalized()), 1.0, 1e-12);

  const ObjectModel m = build_object(s.object);
  EXPECT_EQ(m.pieces.size(), 2u);  // the collision file's two connected pieces
  EXPECT_DOUBLE_EQ(m.mass, 0.118);
  EXPECT_NEAR(m.volume, 0.06 * 0.06 * 0.1, 1e-9);  // from the closed visual mesh
  EXPECT_FALSE(m.decomposed);
  EXPECT_NEAR(m.inertia(2, 2), 0.118 * (0.0036 + 0.0036) / 12, 1e-9);
}

TEST(Scene, MissingFilesAreNamed) {
  const std::string dir = issue_form_dir();
  expect_input_error([&] { load_scene(dir + "/nope.json"); }, {"nope.json", "not found"});
  test::write_text(dir + "/missing_mesh.json", R"({"object": {"mesh": "meshes/gone.obj"}})");
  expect_input_error([&] { load_scene(dir + "/missing_mesh.json"); }, {"missing_mesh.json", "gone.obj"});
  test::write_text(dir + "/missing_coll.json", R"({"object": {"mesh": "meshes/thing.obj", "collision": ["x.stl"]}})");
  expect_input_error([&] { load_scene(dir + "/missing_coll.json"); }, {"x.stl"});
}

TEST(Scene, SharedPathsResolveInTheSharedDataFolder) {
  // "shared:REL" is REL under GENGRASP_SHARED_DIR (the YCB scenes name their meshes so, and a
  // clone without that folder gets a message saying what to set).
  const std::string dir = issue_form_dir();
  const char* before = std::getenv("GENGRASP_SHARED_DIR");
  const std::string saved = before ? before : "";
  setenv("GENGRASP_SHARED_DIR", dir.c_str(), 1);
  const Scene s = parse_scene(R"({"object": {"mesh": "shared:meshes/thing.obj",
                                             "collision": "shared:meshes/thing_vhacd.stl"}})", "t.json", "/elsewhere");
  EXPECT_EQ(s.object.mesh, std::filesystem::path(dir + "/meshes/thing.obj").lexically_normal().string());
  ASSERT_EQ(s.object.collision.size(), 1u);
  setenv("GENGRASP_SHARED_DIR", "/nowhere", 1);
  expect_input_error([&] { parse_scene(R"({"object": {"mesh": "shared:meshes/thing.obj"}})", "t.json", "/tmp"); },
                     {"t.json", "/nowhere/meshes/thing.obj", "shared data folder", "GENGRASP_SHARED_DIR"});
  if (before) setenv("GENGRASP_SHARED_DIR", saved.c_str(), 1); else unsetenv("GENGRASP_SHARED_DIR");
}

TEST(Scene, BadJsonAndBadValues) {
  const std::string dir = test::temp_dir("scene_bad");
  const auto check = [&](const std::string& name, const std::string& text,
                         std::initializer_list<std::string> fragments) {
    SCOPED_TRACE(name);
    test::write_text(dir + "/" + name, text);
    expect_input_error([&] { load_scene(dir + "/" + name); }, fragments);
  };
  check("syntax.json", R"({"object": {"procedural": "box"},)", {"syntax.json", "JSON"});
  check("unknown.json", R"({"object": {"procedural": "teapot"}})", {"teapot", "known"});
  check("negmass.json", R"({"object": {"procedural": "box", "mass": -1}})", {"mass", "positive"});
  check("zeromass.json", R"({"object": {"procedural": "box", "mass": 0}})", {"mass", "positive"});
  check("density.json", R"({"object": {"procedural": "box", "density": -3}})", {"density"});
  check("both.json", R"({"object": {"procedural": "box", "mass": 1, "density": 3}})", {"mass", "density"});
  check("noobject.json", R"({"seed": 1})", {"object", "missing"});
  check("typo.json", R"({"object": {"procedural": "box"}, "camra": {}})", {"camra", "not a known key"});
  check("zeroq.json", R"({"object": {"procedural": "box"}, "pose": {"q": [0, 0, 0, 0]}})", {"pose.q", "zero"});
  check("shortp.json", R"({"object": {"procedural": "box"}, "pose": {"p": [0, 0]}})", {"pose.p", "3 numbers"});
  check("param.json", R"({"object": {"procedural": "box", "params": {"size_x": "big"}}})", {"size_x", "number"});
  check("badparam.json", R"({"object": {"procedural": "box", "params": {"radius": 0.1}}})", {"radius"});
  check("seed.json", R"({"object": {"procedural": "box"}, "seed": -2})", {"seed"});
  check("camera.json", R"({"object": {"procedural": "box"}, "camera": {"look_from": [0,0,1], "look_at": [0,0,1]}})",
        {"camera"});
  check("both_kinds.json", R"({"object": {"procedural": "box", "mesh": "a.obj"}})", {"exactly one"});
}

TEST(Scene, NonUnitQuaternionIsNormalised) {
  const Scene s = parse_scene(R"({"object": {"procedural": "box"}, "pose": {"q": [2, 0, 0, 2]}})", "t.json", "/tmp");
  const Eigen::Quaterniond q(s.X_WO.rotation());
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.X_WO.rotation().determinant(), 1.0, 1e-12);
}

TEST(Scene, ProceduralWithParamsAndSeveralCameras) {
  const Scene s = parse_scene(R"({"object": {"procedural": "mug", "params": {"radius": 0.05}, "density": 800},
      "cameras": [{"look_from": [0.7, 0, 0.4], "look_at": [0, 0, 0.06]},
                  {"look_from": [0, 0.7, 0.4], "look_at": [0, 0, 0.06], "up": [0, 0, 1]}],
      "table": {"size": [1.0, 1.0]}})",
                              "t.json", "/tmp");
  EXPECT_EQ(s.object.procedural, "mug");
  EXPECT_EQ(s.cameras.size(), 2u);
  EXPECT_DOUBLE_EQ(s.table.size.x(), 1.0);
  const ObjectModel m = build_object(s.object);
  EXPECT_NEAR(m.mass, 800 * m.volume, 1e-12);
  EXPECT_GT(m.pieces.size(), 10u);
}

TEST(Scene, ObjectFileReferenceResolvesItsOwnPaths) {
  const std::string dir = test::temp_dir("scene_objfile");
  std::filesystem::create_directories(dir + "/objects/meshes");
  std::filesystem::create_directories(dir + "/scenes");
  test::write_obj(dir + "/objects/meshes/b.obj", make_box_mesh({0.05, 0.05, 0.05}));
  test::write_text(dir + "/objects/b.json", R"({"mesh": "meshes/b.obj", "density": 400})");
  test::write_text(dir + "/scenes/s.json", R"({"object": "../objects/b.json"})");
  const Scene s = load_scene(dir + "/scenes/s.json");
  EXPECT_EQ(s.object.mesh, std::filesystem::path(dir + "/objects/meshes/b.obj").string());
  EXPECT_EQ(s.object.name, "b");
  const ObjectModel m = build_object(s.object);
  EXPECT_TRUE(m.decomposed);  // no convex pieces given: decomposed (a box stays one piece)
  EXPECT_EQ(m.pieces.size(), 1u);
  EXPECT_NEAR(m.mass, 400 * 0.05 * 0.05 * 0.05, 1e-6);  // OBJ text precision
}

TEST(Scene, NonWatertightMeshWithoutPiecesIsRefused) {
  const std::string dir = test::temp_dir("scene_open");
  TriangleMesh open = make_box_mesh({0.05, 0.05, 0.05});
  open.triangles.resize(10);
  test::write_obj(dir + "/open.obj", open);
  test::write_text(dir + "/s.json", R"({"object": {"mesh": "open.obj"}})");
  const Scene s = load_scene(dir + "/s.json");
  expect_input_error([&] { build_object(s.object); }, {"open.obj", "watertight"});
}

TEST(Scene, BundledScenesLoad) {
  const std::string dir = test::source_dir() + "/assets/scenes";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const Scene s = load_scene(e.path().string());
    EXPECT_FALSE(s.cameras.empty());
    const ObjectModel m = build_object(s.object);
    EXPECT_GT(m.mass, 0.0);
    ++n;
  }
  EXPECT_GE(n, 4);
}
