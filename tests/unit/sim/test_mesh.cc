#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "hardware/sim/convex_decomposition.h"
#include "hardware/sim/convex_hull.h"
#include "hardware/sim/procedural_object.h"
#include "hardware/sim/tri_mesh.h"
#include "hardware/sim/triangle_bvh.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

using test::inside_convex;

// A closed cup: an open-topped box (outer 0.1 x 0.1 x 0.1, walls 0.01), made as
// the boundary of the union of five boxes' voxels... built here from a lathe-
// free construction: the square "mug" profile revolved with 4 segments.
TriMesh square_cup() {
  // Revolving with 4 segments gives a square cross-section (rotated 45 degrees).
  return lathe({{0, 0}, {0.07, 0}, {0.07, 0.1}, {0.06, 0.1}, {0.06, 0.01}, {0, 0.01}}, 4);
}

}  // namespace

TEST(TriMesh, BoxMassProperties) {
  const TriMesh box = transformed(box_mesh({0.1, 0.2, 0.3}), make_pose(1, 2, 3, 1, 0, 0, 0));
  EXPECT_TRUE(check_edges(box).watertight());
  const MassProperties mp = mass_properties(box);
  EXPECT_NEAR(mp.volume, 0.006, 1e-12);
  EXPECT_NEAR((mp.com - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  // Solid box: I_xx = V (b^2 + c^2) / 12 for density 1.
  EXPECT_NEAR(mp.inertia(0, 0), 0.006 * (0.04 + 0.09) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1), 0.006 * (0.01 + 0.09) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(2, 2), 0.006 * (0.01 + 0.04) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-14);
}

TEST(TriMesh, OpenMeshIsNotWatertight) {
  TriMesh box = box_mesh({1, 1, 1});
  box.faces.pop_back();
  const EdgeReport r = check_edges(box);
  EXPECT_FALSE(r.watertight());
  EXPECT_EQ(r.boundary_edges, 3);
}

TEST(TriMesh, LatheCylinderIsClosedWithPolygonVolume) {
  const int n = 64;
  const TriMesh cyl = lathe({{0, 0}, {0.05, 0}, {0.05, 0.2}, {0, 0.2}}, n);
  EXPECT_TRUE(check_edges(cyl).watertight());
  const double expected = 0.5 * n * std::sin(2 * M_PI / n) * 0.05 * 0.05 * 0.2;
  EXPECT_NEAR(mass_properties(cyl).volume, expected, 1e-12);
  EXPECT_NEAR(mass_properties(cyl).com.z(), 0.1, 1e-12);
}

TEST(ConvexHull, CubeWithInteriorPoints) {
  std::vector<Eigen::Vector3d> pts;
  Rng rng(3);
  for (int c = 0; c < 8; ++c) pts.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  for (int i = 0; i < 500; ++i) pts.emplace_back(rng.uniform(), rng.uniform(), rng.uniform());
  // Points on faces and edges must not break the hull.
  for (int i = 0; i < 50; ++i) pts.emplace_back(rng.uniform(), 0.0, rng.uniform());
  const TriMesh hull = convex_hull(pts);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.faces.size(), 12u);
  EXPECT_TRUE(check_edges(hull).watertight());
  EXPECT_NEAR(mass_properties(hull).volume, 1.0, 1e-12);
}

TEST(ConvexHull, SpherePointsAndDegenerateInput) {
  std::vector<Eigen::Vector3d> pts;
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) pts.push_back(Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized());
  const TriMesh hull = convex_hull(pts);
  EXPECT_TRUE(check_edges(hull).watertight());
  EXPECT_EQ(hull.vertices.size(), 2000u);
  // An inscribed polytope: a little below the sphere's volume.
  EXPECT_LT(mass_properties(hull).volume, 4.0 / 3.0 * M_PI);
  EXPECT_GT(mass_properties(hull).volume, 0.98 * 4.0 / 3.0 * M_PI);
  // Coplanar points span no volume.
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 20; ++i) flat.emplace_back(rng.uniform(), rng.uniform(), 0.0);
  EXPECT_TRUE(convex_hull(flat).empty());
}

TEST(ConnectedComponents, TouchingBoxesStayApart) {
  // Face to face (shared corners and a shared diagonal, back to back).
  TriMesh two = transformed(box_mesh({0.1, 0.1, 0.1}), make_pose(0, -0.05, 0, 1, 0, 0, 0));
  append_mesh(two, transformed(box_mesh({0.1, 0.1, 0.1}), make_pose(0, 0.05, 0, 1, 0, 0, 0)));
  EXPECT_EQ(connected_components(weld_vertices(two)).size(), 2u);
  // Along one edge only.
  TriMesh edge = box_mesh({0.1, 0.1, 0.1});
  append_mesh(edge, transformed(box_mesh({0.1, 0.1, 0.1}), make_pose(0.1, 0.1, 0, 1, 0, 0, 0)));
  EXPECT_EQ(connected_components(weld_vertices(edge)).size(), 2u);
}

TEST(ConnectedComponents, TwoBoxesInOneMeshSplitIntoTwoPieces) {
  TriMesh two = box_mesh({0.1, 0.1, 0.1});
  append_mesh(two, transformed(box_mesh({0.05, 0.05, 0.2}), make_pose(0.3, 0, 0, 1, 0, 0, 0)));
  // Through an STL file, as V-HACD writes it: no shared vertex indices.
  const std::string dir = test::temp_dir("components");
  test::write_stl(dir + "/two.stl", two);
  const TriMesh loaded = load_mesh(dir + "/two.stl");
  const auto pieces = connected_components(loaded);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
  EXPECT_EQ(pieces[0].faces.size(), 12u);
  EXPECT_TRUE(check_edges(pieces[1]).watertight());
  EXPECT_NEAR(mass_properties(pieces[0]).volume, 0.001, 1e-8);  // STL holds floats
  EXPECT_NEAR(mass_properties(pieces[1]).volume, 0.0005, 1e-8);
  EXPECT_NEAR(mass_properties(pieces[1]).com.x(), 0.3, 1e-6);
}

TEST(LoadMesh, MissingAndEmptyFilesAreInputErrors) {
  EXPECT_THROW_MESSAGE(load_mesh("/nonexistent/mesh.obj"), InputError, "/nonexistent/mesh.obj");
  const std::string dir = test::temp_dir("load");
  test::write_text(dir + "/empty.obj", "# nothing\n");
  EXPECT_THROW_MESSAGE(load_mesh(dir + "/empty.obj"), InputError, "empty.obj");
  test::write_obj(dir + "/box.obj", box_mesh({1, 2, 3}));
  const TriMesh m = load_mesh(dir + "/box.obj", Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_NEAR(bounds(m).size().z(), 1.5, 1e-9);
}

TEST(TriangleBvh, NearestHitAndInsideTest) {
  const TriangleBvh bvh(box_mesh({1, 1, 1}));
  TriangleBvh::Hit hit;
  ASSERT_TRUE(bvh.intersect({0.1, 0.2, 5}, {0, 0, -1}, 100, &hit));
  EXPECT_NEAR(hit.t, 4.5, 1e-12);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-12);
  EXPECT_FALSE(bvh.intersect({2, 2, 5}, {0, 0, -1}, 100, &hit));
  EXPECT_FALSE(bvh.intersect({0.1, 0.2, 5}, {0, 0, -1}, 4.0, &hit));  // beyond t_max
  EXPECT_TRUE(bvh.contains({0.1, -0.3, 0.4}));
  EXPECT_FALSE(bvh.contains({0.1, -0.3, 0.6}));
}

TEST(ConvexDecomposition, CupKeepsItsOpening) {
  const TriMesh cup = square_cup();
  ASSERT_TRUE(check_edges(cup).watertight());
  const auto pieces = convex_decomposition(cup, "cup");
  EXPECT_GT(pieces.size(), 1u);
  EXPECT_LE(static_cast<int>(pieces.size()), DecompositionParams{}.max_pieces);
  // The opening stays open: its centre is inside no piece (the hull would fill it).
  const Eigen::Vector3d cavity(0, 0, 0.06);
  for (const auto& p : pieces) EXPECT_FALSE(inside_convex(p, cavity));
  EXPECT_TRUE(inside_convex(convex_hull(cup.vertices), cavity));
  // The pieces cover the solid: wall and bottom points are inside some piece.
  // (The 4-segment lathe's faces are centred on the diagonals, 0.0424 to 0.0495 out.)
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.0325, 0.0325, 0.05), Eigen::Vector3d(0, 0, 0.005),
                                   Eigen::Vector3d(0.0325, -0.0325, 0.095)}) {
    bool covered = false;
    for (const auto& p : pieces) covered = covered || inside_convex(p, q);
    EXPECT_TRUE(covered) << q.transpose();
  }
  // Total volume near the solid's (voxel error and allowed concavity).
  double v = 0;
  for (const auto& p : pieces) v += mass_properties(p).volume;
  const double solid = mass_properties(cup).volume;
  EXPECT_GT(v, 0.9 * solid);
  EXPECT_LT(v, 1.35 * solid);
}

TEST(ConvexDecomposition, ConvexSolidStaysOnePiece) {
  const auto pieces = convex_decomposition(box_mesh({0.1, 0.05, 0.2}), "box");
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(mass_properties(pieces[0]).volume, 0.001, 1e-6);
}

TEST(ConvexDecomposition, OpenMeshIsAnInputError) {
  TriMesh box = box_mesh({1, 1, 1});
  box.faces.pop_back();
  EXPECT_THROW_MESSAGE(convex_decomposition(box, "open.obj"), InputError, "open.obj");
}

TEST(Procedural, EveryObjectBuildsWithPieces) {
  for (const std::string& name : procedural_names()) {
    SCOPED_TRACE(name);
    const ProceduralObject o = make_procedural(name, {}, "test");
    EXPECT_FALSE(o.visual.empty());
    EXPECT_FALSE(o.pieces.empty());
    EXPECT_GT(o.default_mass, 0.05);
    EXPECT_LT(o.default_mass, 1.5);
    // Base at z = 0, centred on the axis.
    const Bounds b = bounds(o.visual);
    EXPECT_NEAR(b.lo.z(), 0.0, 1e-9);
    for (const auto& p : o.pieces) {
      EXPECT_TRUE(check_edges(p).watertight());
      EXPECT_GT(mass_properties(p).volume, 0.0);
    }
  }
}

TEST(Procedural, MugAndBowlPiecesLeaveTheInsideOpen) {
  const ProceduralObject mug = make_procedural("mug", {}, "test");
  for (const auto& p : mug.pieces) EXPECT_FALSE(inside_convex(p, {0, 0, 0.07}));
  // The handle's hole stays open too.
  for (const auto& p : mug.pieces) EXPECT_FALSE(inside_convex(p, {0.055 + 0.015, 0, 0.065}));
  const ProceduralObject bowl = make_procedural("bowl", {}, "test");
  for (const auto& p : bowl.pieces) EXPECT_FALSE(inside_convex(p, {0, 0, 0.05}));
}

TEST(Procedural, BadNamesAndParametersAreInputErrors) {
  EXPECT_THROW_MESSAGE(make_procedural("teapot", {}, "scene.json"), InputError, "teapot");
  EXPECT_THROW_MESSAGE(make_procedural("box", {{"width", 0.1}}, "scene.json"), InputError, "width");
  EXPECT_THROW_MESSAGE(make_procedural("box", {{"size_x", -0.1}}, "scene.json"), InputError, "size_x");
  EXPECT_THROW_MESSAGE(make_procedural("bottle", {{"neck_radius", 0.06}}, "scene.json"), InputError, "neck_radius");
  const ProceduralObject big = make_procedural("box", {{"size_z", 0.36}}, "test");
  EXPECT_NEAR(big.default_mass, 0.8, 1e-9);  // the default mass scales with the volume
}

TEST(YcbMug, VhacdFileSplitsIntoConvexPieces) {
  if (!test::have_ycb_mug()) GTEST_SKIP() << "no ../shared YCB mug";
  const TriMesh vhacd = load_mesh(test::ycb_mug_dir() + "/textured_vhacd.stl");
  const auto pieces = connected_components(vhacd);
  // V-HACD wrote 64 hulls; welded, many share vertices and edges with neighbours.
  EXPECT_EQ(pieces.size(), 64u);
  for (const auto& p : pieces) EXPECT_TRUE(check_edges(p).watertight());
}
