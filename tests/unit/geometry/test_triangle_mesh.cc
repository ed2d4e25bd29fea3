// The geometry layer every mesh goes through (the hand's links, the simulator's objects, the
// depth camera's world): one mesh type, its topology, mass properties, the loader and the one BVH
// (rays, inside tests, boxes and closest points).
#include <gtest/gtest.h>

#include "../expect_error.h"
#include "../test_files.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/geometry/closest_point.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/mass_properties.h"
#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/triangle_bvh.h"

using namespace gengrasp;

TEST(TriangleMesh, BoxMeshIsClosedWithPositiveVolume) {
  const TriangleMesh m = make_box_mesh(Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(mass_properties(m).volume, 6.0, 1e-12);
  EXPECT_NEAR(mesh_area(m), 22.0, 1e-12);
  TriangleMesh open = m;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed(open));
  // Welding a triangle soup (every triangle with its own vertices) recovers the closed box.
  TriangleMesh soup;
  for (const auto& t : m.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(m.vertices[t[k]]);
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  EXPECT_FALSE(is_closed(soup));
  const TriangleMesh welded = weld_vertices(soup);
  EXPECT_EQ(welded.vertices.size(), 8u);
  EXPECT_TRUE(is_closed(welded));
}

TEST(TriangleMesh, BoxMassProperties) {
  const TriangleMesh box = transform_mesh(make_pose(1, 2, 3, 1, 0, 0, 0), make_box_mesh({0.1, 0.2, 0.3}));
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

TEST(TriangleMesh, OpenMeshIsNotWatertight) {
  TriangleMesh box = make_box_mesh({1, 1, 1});
  box.triangles.pop_back();
  const EdgeReport r = check_edges(box);
  EXPECT_FALSE(r.watertight());
  EXPECT_EQ(r.boundary_edges, 3);
}

TEST(ConnectedComponents, TouchingBoxesStayApart) {
  // Face to face (shared corners and a shared diagonal, back to back).
  TriangleMesh two = transform_mesh(make_pose(0, -0.05, 0, 1, 0, 0, 0), make_box_mesh({0.1, 0.1, 0.1}));
  append_mesh(two, transform_mesh(make_pose(0, 0.05, 0, 1, 0, 0, 0), make_box_mesh({0.1, 0.1, 0.1})));
  EXPECT_EQ(connected_components(weld_vertices(two)).size(), 2u);
  // Along one edge only.
  TriangleMesh edge = make_box_mesh({0.1, 0.1, 0.1});
  append_mesh(edge, transform_mesh(make_pose(0.1, 0.1, 0, 1, 0, 0, 0), make_box_mesh({0.1, 0.1, 0.1})));
  EXPECT_EQ(connected_components(weld_vertices(edge)).size(), 2u);
}

TEST(ConnectedComponents, TwoBoxesInOneMeshSplitIntoTwoPieces) {
  TriangleMesh two = make_box_mesh({0.1, 0.1, 0.1});
  append_mesh(two, transform_mesh(make_pose(0.3, 0, 0, 1, 0, 0, 0), make_box_mesh({0.05, 0.05, 0.2})));
  // Through an STL file, as V-HACD writes it: no shared vertex indices.
  const std::string dir = test_files::temp_dir("components");
  test_files::write_stl(dir + "/two.stl", two);
  const TriangleMesh loaded = load_triangle_mesh(dir + "/two.stl");
  const auto pieces = connected_components(loaded);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
  EXPECT_EQ(pieces[0].triangles.size(), 12u);
  EXPECT_TRUE(check_edges(pieces[1]).watertight());
  EXPECT_NEAR(mass_properties(pieces[0]).volume, 0.001, 1e-8);  // STL holds floats
  EXPECT_NEAR(mass_properties(pieces[1]).volume, 0.0005, 1e-8);
  EXPECT_NEAR(mass_properties(pieces[1]).com.x(), 0.3, 1e-6);
}

TEST(LoadMesh, MissingAndEmptyFilesAreInputErrors) {
  EXPECT_THROW_MESSAGE(load_triangle_mesh("/nonexistent/mesh.obj"), InputError, "/nonexistent/mesh.obj");
  const std::string dir = test_files::temp_dir("load");
  test_files::write_text(dir + "/empty.obj", "# nothing\n");
  EXPECT_THROW_MESSAGE(load_triangle_mesh(dir + "/empty.obj"), InputError, "empty.obj");
  test_files::write_obj(dir + "/box.obj", make_box_mesh({1, 2, 3}));
  const TriangleMesh m = load_triangle_mesh(dir + "/box.obj", Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_NEAR(bounds(m).sizes().z(), 1.5, 1e-9);
}

TEST(TriangleBvh, NearestHitAndInsideTest) {
  const TriangleBvh bvh(make_box_mesh({1, 1, 1}));
  TriangleBvh::Hit hit;
  ASSERT_TRUE(bvh.intersect({0.1, 0.2, 5}, {0, 0, -1}, 100, &hit));
  EXPECT_NEAR(hit.t, 4.5, 1e-12);
  EXPECT_NEAR(hit.normal.z(), 1.0, 1e-12);
  EXPECT_FALSE(bvh.intersect({2, 2, 5}, {0, 0, -1}, 100, &hit));
  EXPECT_FALSE(bvh.intersect({0.1, 0.2, 5}, {0, 0, -1}, 4.0, &hit));  // beyond t_max
  EXPECT_TRUE(bvh.contains({0.1, -0.3, 0.4}));
  EXPECT_FALSE(bvh.contains({0.1, -0.3, 0.6}));
}

// The closest point by brute force, the lowest triangle index winning ties.
static TriangleBvh::Closest closest_by_brute_force(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  TriangleBvh::Closest best;
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    TriangleFeature f;
    const Eigen::Vector3d q = closest_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], &f);
    const double d2 = (p - q).squaredNorm();
    if (d2 < best.distance_squared) best = {i, f, q, d2};
  }
  return best;
}

TEST(TriangleBvh, ClosestIsTheBruteForceAnswerWhateverTheSeed) {
  // A hull of 400 random points (hundreds of triangles, many leaves) and a box, whose corners and
  // edges give exact ties between triangles: the answer must be the same triangle, point and
  // distance as the brute force, so the hierarchy's layout can never show in a result.
  Rng rng(31);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 400; ++i) points.emplace_back(0.05 * rng.normal(), 0.03 * rng.normal(), 0.08 * rng.normal());
  for (const TriangleMesh& mesh : {convex_hull(points), make_box_mesh({0.04, 0.06, 0.1})}) {
    const TriangleBvh bvh(mesh);
    const int n = static_cast<int>(mesh.triangles.size());
    ASSERT_GT(n, 8);
    for (int k = 0; k < 3000; ++k) {
      Eigen::Vector3d p(0.12 * rng.normal(), 0.12 * rng.normal(), 0.12 * rng.normal());
      if (k % 3 == 0) p = mesh.vertices[k % mesh.vertices.size()] * (1.0 + 0.5 * rng.uniform());  // beyond a corner
      const TriangleBvh::Closest want = closest_by_brute_force(mesh, p);
      for (int seed : {-1, static_cast<int>(rng.uniform() * n), n + 5}) {
        const TriangleBvh::Closest got = bvh.closest(p, seed);
        ASSERT_EQ(got.triangle, want.triangle) << p.transpose() << " seed " << seed;
        ASSERT_EQ(got.distance_squared, want.distance_squared);
        ASSERT_EQ(got.point, want.point);
        ASSERT_EQ(got.feature, want.feature);
      }
    }
  }
  EXPECT_EQ(TriangleBvh(TriangleMesh{}).closest({0, 0, 0}).triangle, -1);
}

TEST(TriangleMesh, EmptyMeshIsNotClosedThoughItHasNoBadEdge) {
  const TriangleMesh empty;
  EXPECT_TRUE(check_edges(empty).watertight());
  EXPECT_FALSE(is_closed(empty));
}

TEST(TriangleMesh, WeldWithAToleranceMergesNearVerticesAndKeepsTheFirst) {
  TriangleMesh m = make_box_mesh({1, 1, 1});
  const Eigen::Vector3d first = m.vertices[0];
  // A copy of vertex 0 moved by a micrometre, used by one triangle in its place.
  m.vertices.push_back(first + Eigen::Vector3d(1e-6, 0, 0));
  m.triangles[0][0] = static_cast<int>(m.vertices.size()) - 1;
  EXPECT_FALSE(is_closed(m));
  EXPECT_EQ(weld_vertices(m).vertices.size(), 9u);  // exact welding keeps it apart
  const TriangleMesh welded = weld_vertices(m, 1e-5);
  EXPECT_EQ(welded.vertices.size(), 8u);
  EXPECT_EQ(welded.vertices[0], first);
  EXPECT_TRUE(is_closed(welded));
}

TEST(TriangleMesh, WeldingDropsTrianglesThatRepeatAVertexButKeepsUnusedVertices) {
  TriangleMesh m = make_box_mesh({1, 1, 1});
  m.vertices.push_back(Eigen::Vector3d(5, 5, 5));  // used by no triangle
  m.vertices.push_back(m.vertices[1]);             // a duplicate of vertex 1
  m.triangles.emplace_back(0, 1, 9);               // collapses to (0, 1, 1) when welded
  const TriangleMesh welded = weld_vertices(m);
  EXPECT_EQ(welded.triangles.size(), 12u);
  EXPECT_EQ(welded.vertices.size(), 9u);  // the unused vertex stays
  EXPECT_TRUE(is_closed(welded));
}

TEST(TriangleMesh, RemovingDegenerateTrianglesDropsZeroAreaOnesAndUnusedVertices) {
  TriangleMesh m = make_box_mesh({1, 2, 3});
  m.vertices.push_back(Eigen::Vector3d(7, 7, 7));  // unused
  m.vertices.push_back(0.5 * (m.vertices[0] + m.vertices[1]));
  m.triangles.emplace_back(0, 9, 1);               // on one line: zero area
  const TriangleMesh clean = remove_degenerate_triangles(m);
  EXPECT_EQ(clean.triangles.size(), 12u);
  EXPECT_EQ(clean.vertices.size(), 8u);
  EXPECT_TRUE(is_closed(clean));
  EXPECT_NEAR(mass_properties(clean).volume, 6.0, 1e-12);
}

TEST(TriangleMesh, AMirroringTransformKeepsTrianglesFacingOut) {
  Pose X_mirror = Pose::Identity();
  X_mirror.linear() = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const TriangleMesh mirrored = transform_mesh(X_mirror, make_box_mesh({1, 2, 3}));
  EXPECT_NEAR(mass_properties(mirrored).volume, 6.0, 1e-12);
  EXPECT_EQ(check_edges(mirrored).misoriented_edges, 0);
}

TEST(LoadMesh, AClosedMeshWithASliverStaysClosedAndTheHandsCleanupDropsTheSliver) {
  // A box whose triangle (a, b, c) is split at the midpoint m of edge ab, the T-junction closed
  // by the zero-area sliver (a, b, m), as CAD exports write them: closed only with the sliver.
  TriangleMesh box = make_box_mesh({1, 1, 1});
  const Eigen::Vector3i t = box.triangles[0];
  const int m = static_cast<int>(box.vertices.size());
  box.vertices.push_back(0.5 * (box.vertices[t[0]] + box.vertices[t[1]]));
  box.triangles[0] = Eigen::Vector3i(t[0], m, t[2]);
  box.triangles.emplace_back(m, t[1], t[2]);
  box.triangles.emplace_back(t[0], t[1], m);
  ASSERT_TRUE(is_closed(box));
  const std::string dir = test_files::temp_dir("sliver");
  test_files::write_obj(dir + "/sliver.obj", box);
  const TriangleMesh loaded = load_triangle_mesh(dir + "/sliver.obj");
  EXPECT_EQ(loaded.triangles.size(), 14u);
  EXPECT_TRUE(is_closed(loaded));  // the simulator's solids keep their inside
  const TriangleMesh cleaned = remove_degenerate_triangles(loaded);
  EXPECT_EQ(cleaned.triangles.size(), 13u);
  EXPECT_FALSE(is_closed(cleaned));  // what the hand's link surfaces get: no zero-area normal
}
