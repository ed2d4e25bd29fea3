// Convex hulls and the convex decomposition the simulator collides objects with (a concave
// solid's pieces are tested with the procedural objects, tests/unit/sim).
#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/geometry/convex_decomposition.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_topology.h"

using namespace gengrasp;

TEST(ConvexHull, CubeWithInteriorPoints) {
  std::vector<Eigen::Vector3d> pts;
  Rng rng(3);
  for (int c = 0; c < 8; ++c) pts.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  for (int i = 0; i < 500; ++i) pts.emplace_back(rng.uniform(), rng.uniform(), rng.uniform());
  // Points on faces and edges must not break the hull.
  for (int i = 0; i < 50; ++i) pts.emplace_back(rng.uniform(), 0.0, rng.uniform());
  const TriangleMesh hull = convex_hull(pts);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_TRUE(check_edges(hull).watertight());
  EXPECT_NEAR(mass_properties(hull).volume, 1.0, 1e-12);
}

TEST(ConvexHull, SpherePointsAndDegenerateInput) {
  std::vector<Eigen::Vector3d> pts;
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) pts.push_back(Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized());
  const TriangleMesh hull = convex_hull(pts);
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

TEST(ConvexDecomposition, ConvexSolidStaysOnePiece) {
  const auto pieces = convex_decomposition(make_box_mesh({0.1, 0.05, 0.2}), "box");
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_NEAR(mass_properties(pieces[0]).volume, 0.001, 1e-6);
}

TEST(ConvexDecomposition, OpenMeshIsAnInputError) {
  TriangleMesh box = make_box_mesh({1, 1, 1});
  box.triangles.pop_back();
  EXPECT_THROW_MESSAGE(convex_decomposition(box, "open.obj"), InputError, "open.obj");
}
