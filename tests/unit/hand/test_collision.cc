// FCL collision: hand links with each other, with a mesh, with the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/random.h"
#include "core/hand/collision.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "hand_test_util.h"
#include "../common/shared_data.h"

using namespace gengrasp;

namespace {

bool has_pair(const std::vector<LinkPair>& pairs, const HandModel& m, const std::string& a,
              const std::string& b) {
  const int ia = m.link_index(a), ib = m.link_index(b);
  return std::any_of(pairs.begin(), pairs.end(), [&](const LinkPair& p) {
    return (p.a == ia && p.b == ib) || (p.a == ib && p.b == ia);
  });
}

}  // namespace

TEST(Collision, BundledHandSelfCollision) {
  const HandModel m = load_hand(test::bundled_hand_path());
  const HandCollision collision(m);
  HandWorkspace ws = make_workspace(m);
  // Adjacent links are never tested; neighbouring fingers are.
  EXPECT_FALSE(has_pair(collision.self_pairs(), m, "palm", "index_proximal"));
  EXPECT_FALSE(has_pair(collision.self_pairs(), m, "index_proximal", "index_middle"));
  EXPECT_TRUE(has_pair(collision.self_pairs(), m, "index_proximal", "middle_proximal"));
  EXPECT_TRUE(has_pair(collision.self_pairs(), m, "thumb_distal", "index_distal"));

  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dof());
  forward_kinematics(m, Pose::Identity(), q, ws);
  EXPECT_FALSE(collision.self_collision(ws));
  // Index and middle spread towards each other: their 4 mm gap closes.
  q[m.dof_index("index_abduction")] = 0.26;
  q[m.dof_index("middle_abduction")] = -0.26;
  forward_kinematics(m, Pose::Identity(), q, ws);
  std::vector<LinkPair> pairs;
  EXPECT_TRUE(collision.self_collision(ws, &pairs));
  EXPECT_TRUE(has_pair(pairs, m, "index_proximal", "middle_proximal")) << pairs.size();
  for (const LinkPair& p : pairs) EXPECT_LT(p.a, p.b);
}

TEST(Collision, BundledHandTable) {
  const HandModel m = load_hand(test::bundled_hand_path());
  const HandCollision collision(m);
  HandWorkspace ws = make_workspace(m);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dof());
  // Fingers pointing down (180 degrees about x); the middle fingertip is 0.2895 m below the wrist.
  const auto place = [&](double z) {
    forward_kinematics(m, make_pose(0.3, 0.1, z, 0, 1, 0, 0), q, ws);
  };
  place(0.2895 + 0.001);
  EXPECT_FALSE(collision.table_collision(ws, 0.0));
  place(0.2895 - 0.001);
  std::vector<int> links;
  EXPECT_TRUE(collision.table_collision(ws, 0.0, &links));
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(m.link(links[0]).name, "middle_distal");
  // A higher table.
  place(0.5);
  EXPECT_TRUE(collision.table_collision(ws, 0.25));
}

TEST(Collision, BundledHandAgainstAMesh) {
  const HandModel m = load_hand(test::bundled_hand_path());
  const HandCollision collision(m);
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, Pose::Identity(), Eigen::VectorXd::Zero(m.num_dof()), ws);
  const CollisionMesh cube(make_box_mesh(Eigen::Vector3d(0.04, 0.04, 0.04)));
  // In front of the palm (palm face at x = 0.0225; the thumb is higher up on the +y side).
  const auto at = [](double x) { return make_pose(x, -0.02, 0.08, 1, 0, 0, 0); };
  EXPECT_FALSE(collision.mesh_collision(ws, cube, at(0.0225 + 0.02 + 0.002)));
  std::vector<int> links;
  EXPECT_TRUE(collision.mesh_collision(ws, cube, at(0.0225 + 0.02 - 0.002), &links));
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(m.link(links[0]).name, "palm");
}

TEST(Collision, AllegroHandWithMeshLinks) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  const HandCollision collision(m);
  EXPECT_FALSE(collision.self_pairs().empty());
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, Pose::Identity(), reference_configuration(m), ws);
  EXPECT_FALSE(collision.self_collision(ws));
  // A small cube at the index fingertip (a mesh link) collides with it only.
  const int tip = m.link_index("link_3.0_tip");
  const CollisionMesh cube(make_box_mesh(Eigen::Vector3d(0.01, 0.01, 0.01)));
  std::vector<int> links;
  EXPECT_TRUE(collision.mesh_collision(ws, cube, ws.X_WL[tip], &links));
  ASSERT_FALSE(links.empty());
  EXPECT_NE(std::find(links.begin(), links.end(), tip), links.end());
  EXPECT_FALSE(collision.mesh_collision(ws, cube, make_pose(1, 1, 1, 1, 0, 0, 0)));
  // The hand hangs from base_link; its lowest point is tens of centimetres from z = -1.
  EXPECT_FALSE(collision.table_collision(ws, -1.0));
  EXPECT_TRUE(collision.table_collision(ws, 0.0));
}

TEST(Collision, AMeshLinkMeetsTheTableExactlyWhenItsLowestVertexDoes) {
  // The table test of mesh links compares vertex heights (FCL visits every triangle for a
  // half-space): the answer must be the mesh's lowest point against the plane, either side.
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  const HandCollision collision(m);
  HandWorkspace ws = make_workspace(m);
  const int tip = m.link_index("link_3.0_tip");
  Rng rng(5);
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    forward_kinematics(m, make_pose(Eigen::Vector3d(0, 0, 0.3), q), reference_configuration(m), ws);
    // The tip's lowest vertex in the world.
    double lowest = INFINITY;
    for (const Shape& s : m.surface(tip).shapes())
      for (const Eigen::Vector3d& v : s.mesh->mesh().vertices) lowest = std::min(lowest, (ws.X_WL[tip] * s.X_LS * v).z());
    // Every other link's bounding sphere bottom: the table must pass under all of them.
    double others = INFINITY;
    for (int l = 0; l < m.num_links(); ++l)
      if (l != tip && !m.surface(l).empty())
        others = std::min(others, (ws.X_WL[l] * m.surface(l).sphere_center()).z() - m.surface(l).sphere_radius());
    if (lowest > others - 1e-4) continue;  // another link is lower: not this mesh's test
    ++tested;
    std::vector<int> links;
    EXPECT_TRUE(collision.table_collision(ws, lowest + 1e-6, &links));
    EXPECT_EQ(links, std::vector<int>{tip});
    EXPECT_FALSE(collision.table_collision(ws, lowest - 1e-6));
  }
  EXPECT_GE(tested, 5);
}
