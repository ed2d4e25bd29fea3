#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/geometry/convex_decomposition.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_topology.h"
#include "hardware/sim/objects/procedural_object.h"
#include "sim_test_util.h"

using namespace gengrasp;
using namespace gengrasp::sim;

namespace {

using test::inside_convex;

// A closed cup: an open-topped box (outer 0.1 x 0.1 x 0.1, walls 0.01), made as
// the boundary of the union of five boxes' voxels... built here from a lathe-
// free construction: the square "mug" profile revolved with 4 segments.
TriangleMesh square_cup() {
  // Revolving with 4 segments gives a square cross-section (rotated 45 degrees).
  return lathe({{0, 0}, {0.07, 0}, {0.07, 0.1}, {0.06, 0.1}, {0.06, 0.01}, {0, 0.01}}, 4);
}

}  // namespace

TEST(TriangleMesh, LatheCylinderIsClosedWithPolygonVolume) {
  const int n = 64;
  const TriangleMesh cyl = lathe({{0, 0}, {0.05, 0}, {0.05, 0.2}, {0, 0.2}}, n);
  EXPECT_TRUE(check_edges(cyl).watertight());
  const double expected = 0.5 * n * std::sin(2 * M_PI / n) * 0.05 * 0.05 * 0.2;
  EXPECT_NEAR(mass_properties(cyl).volume, expected, 1e-12);
  EXPECT_NEAR(mass_properties(cyl).com.z(), 0.1, 1e-12);
}

TEST(ConvexDecomposition, CupKeepsItsOpening) {
  const TriangleMesh cup = square_cup();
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

TEST(Procedural, EveryObjectBuildsWithPieces) {
  for (const std::string& name : procedural_names()) {
    SCOPED_TRACE(name);
    const ProceduralObject o = make_procedural(name, {}, "test");
    EXPECT_FALSE(o.visual.empty());
    EXPECT_FALSE(o.pieces.empty());
    EXPECT_GT(o.default_mass, 0.05);
    EXPECT_LT(o.default_mass, 1.5);
    // Base at z = 0, centred on the axis.
    const Eigen::AlignedBox3d b = bounds(o.visual);
    EXPECT_NEAR(b.min().z(), 0.0, 1e-9);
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
  const TriangleMesh vhacd = load_triangle_mesh(test::ycb_mug_dir() + "/textured_vhacd.stl");
  const auto pieces = connected_components(vhacd);
  // V-HACD wrote 64 hulls; welded, many share vertices and edges with neighbours.
  EXPECT_EQ(pieces.size(), 64u);
  for (const auto& p : pieces) EXPECT_TRUE(check_edges(p).watertight());
}
