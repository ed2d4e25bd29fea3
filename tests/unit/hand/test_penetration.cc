// The point-cloud penetration query: sign and magnitude, and agreement with brute force.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/hand/penetration.h"
#include "hand_test_util.h"
#include "../common/shared_data.h"

using namespace gengrasp;

namespace {

// Per contact link: max depth and count of points inside, by testing every point.
PenetrationResult brute_force(const HandModel& m, const HandWorkspace& ws,
                              const std::vector<Eigen::Vector3d>& cloud) {
  PenetrationResult r;
  for (int link : m.contact_links()) {
    double depth = 0;
    int inside = 0;
    const Pose X_LW = ws.X_WL[link].inverse();
    for (const Eigen::Vector3d& p : cloud) {
      const double sd = m.surface(link).signed_distance(X_LW * p);
      if (sd < 0) {
        ++inside;
        depth = std::max(depth, -sd);
      }
    }
    r.link_depth.push_back(depth);
    r.link_points.push_back(inside);
    if (depth > r.max_depth) {
      r.max_depth = depth;
      r.deepest_link = link;
    }
  }
  return r;
}

// Points uniform in the box `b` grown by `margin`.
std::vector<Eigen::Vector3d> cloud_in(const Eigen::AlignedBox3d& b, double margin, int n, Rng& rng) {
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < n; ++i)
    cloud.emplace_back(rng.uniform(b.min().x() - margin, b.max().x() + margin),
                       rng.uniform(b.min().y() - margin, b.max().y() + margin),
                       rng.uniform(b.min().z() - margin, b.max().z() + margin));
  return cloud;
}

void compare_with_brute_force(const HandModel& m, std::uint64_t seed) {
  Rng rng(seed);
  HandWorkspace ws = make_workspace(m);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(m.num_dof());
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(m.lower_limits()[i], m.upper_limits()[i]);
    const Pose X_W = make_pose(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(),
                               rng.normal(), rng.normal());
    forward_kinematics(m, X_W, q, ws);
    const std::vector<Eigen::Vector3d> cloud = cloud_in(hand_bounds(m, ws, false), 0.01, 15000, rng);
    const PenetrationQuery query(m, cloud);
    PenetrationResult got = query.make_result();
    query.evaluate(ws, got);
    const PenetrationResult want = brute_force(m, ws, cloud);
    ASSERT_EQ(got.link_depth.size(), want.link_depth.size());
    int links_hit = 0;
    for (size_t i = 0; i < want.link_depth.size(); ++i) {
      EXPECT_NEAR(got.link_depth[i], want.link_depth[i], 1e-12) << m.link(m.contact_links()[i]).name;
      EXPECT_EQ(got.link_points[i], want.link_points[i]) << m.link(m.contact_links()[i]).name;
      links_hit += want.link_points[i] > 0;
    }
    EXPECT_NEAR(got.max_depth, want.max_depth, 1e-12);
    EXPECT_EQ(got.deepest_link, want.deepest_link);
    // deepest(): the same depth; `above` it when nothing is deeper; stopped at
    // give_up with a depth that is reached but not beyond the deepest.
    bool complete = false;
    EXPECT_NEAR(query.deepest(ws, 0.0, INFINITY, &complete), want.max_depth, 1e-12);
    EXPECT_TRUE(complete);
    EXPECT_NEAR(query.deepest(ws, 0.5 * want.max_depth, INFINITY, &complete), want.max_depth, 1e-12);
    EXPECT_EQ(query.deepest(ws, want.max_depth + 0.01, INFINITY, &complete), want.max_depth + 0.01);
    const double stopped = query.deepest(ws, 0.0, 0.25 * want.max_depth, &complete);
    EXPECT_FALSE(complete);
    EXPECT_GE(stopped, 0.25 * want.max_depth);
    EXPECT_LE(stopped, want.max_depth + 1e-12);
    EXPECT_GT(links_hit, 5);  // the test means something
    // The grid spares most points an exact test.
    EXPECT_LT(got.points_tested, 15000L * static_cast<long>(m.contact_links().size()) / 4);
  }
}

}  // namespace

TEST(Penetration, SignAndMagnitudeForABoxLink) {
  test::TempDir dir("pen");
  const std::string path = dir.write(
      "box.urdf", test::robot("<link name=\"b\"><collision><origin xyz=\"0.1 0 0\"/><geometry>"
                              "<box size=\"0.04 0.02 0.06\"/></geometry></collision></link>"));
  const HandModel m = load_hand(path);
  HandWorkspace ws = make_workspace(m);
  // The link is turned 90 degrees about z and moved: the box's x edge runs along world y.
  const Pose X_W = make_pose(1.0, 2.0, 3.0, std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4));
  forward_kinematics(m, X_W, Eigen::VectorXd(), ws);
  const Eigen::Vector3d c_W = X_W * Eigen::Vector3d(0.1, 0, 0);
  const auto query_depth = [&](const std::vector<Eigen::Vector3d>& cloud) {
    const PenetrationQuery q(m, cloud);
    PenetrationResult r = q.make_result();
    q.evaluate(ws, r);
    return r;
  };
  // At the centre: 1 cm deep (the half thickness along the box's y).
  PenetrationResult r = query_depth({c_W});
  EXPECT_NEAR(r.max_depth, 0.01, 1e-12);
  EXPECT_EQ(r.deepest_link, 0);
  EXPECT_EQ(r.link_points[0], 1);
  // 3 mm inside the box's +x face (world +y after the turn).
  r = query_depth({c_W + Eigen::Vector3d(0, 0.017, 0)});
  EXPECT_NEAR(r.max_depth, 0.003, 1e-12);
  // Just outside: no penetration, and the sign of the distance says so.
  r = query_depth({c_W + Eigen::Vector3d(0, 0.0201, 0), c_W + Eigen::Vector3d(0.5, 0, 0)});
  EXPECT_EQ(r.max_depth, 0.0);
  EXPECT_EQ(r.deepest_link, -1);
  EXPECT_EQ(r.link_points[0], 0);
  // The deepest of several points counts.
  r = query_depth({c_W + Eigen::Vector3d(0, 0, 0.025), c_W + Eigen::Vector3d(0, 0.012, 0),
                   c_W + Eigen::Vector3d(0.002, 0, 0.029)});
  EXPECT_NEAR(r.max_depth, 0.008, 1e-12);
  EXPECT_EQ(r.link_points[0], 3);
  // An empty cloud and non-finite points are harmless.
  r = query_depth({});
  EXPECT_EQ(r.max_depth, 0.0);
  r = query_depth({Eigen::Vector3d(NAN, 0, 0), c_W});
  EXPECT_NEAR(r.max_depth, 0.01, 1e-12);
}

TEST(Penetration, SphereAndMeshLinks) {
  test::TempDir dir("pen2");
  dir.write("cube.obj", test::cube_obj());
  const std::string path = dir.write(
      "two.urdf",
      test::robot("<link name=\"s\"><collision><geometry><sphere radius=\"0.02\"/></geometry>"
                  "</collision></link><link name=\"m\"><collision><geometry><mesh "
                  "filename=\"cube.obj\" scale=\"0.04 0.04 0.04\"/></geometry></collision></link>"
                  "<joint name=\"j\" type=\"prismatic\"><parent link=\"s\"/><child link=\"m\"/>"
                  "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" "
                  "velocity=\"1\"/></joint>"));
  const HandModel m = load_hand(path);
  HandWorkspace ws = make_workspace(m);
  Eigen::VectorXd q(1);
  q << 0.5;
  forward_kinematics(m, Pose::Identity(), q, ws);
  const std::vector<Eigen::Vector3d> cloud = {{0.005, 0, 0}, {0.5, 0.015, 0}, {0.5, 0.03, 0}};
  const PenetrationQuery query(m, cloud);
  PenetrationResult r = query.make_result();
  query.evaluate(ws, r);
  EXPECT_NEAR(r.link_depth[0], 0.015, 1e-12);  // sphere: radius - 5 mm
  EXPECT_NEAR(r.link_depth[1], 0.005, 1e-12);  // cube of 4 cm: 2 cm - 1.5 cm
  EXPECT_EQ(r.link_points[1], 1);
  EXPECT_EQ(r.deepest_link, 0);
}

TEST(Penetration, BundledHandMatchesBruteForce) {
  compare_with_brute_force(load_hand(test::bundled_hand_path()), 21);
}

TEST(Penetration, AllegroHandMatchesBruteForce) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  compare_with_brute_force(load_hand(test::allegro_path()), 22);
}

TEST(Penetration, CoarseGridGivesTheSameAnswer) {
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  forward_kinematics(m, Pose::Identity(), Eigen::VectorXd::Constant(m.num_dof(), 0.3), ws);
  Rng rng(4);
  const auto cloud = cloud_in(hand_bounds(m, ws), 0.0, 5000, rng);
  PenetrationParams coarse;
  coarse.max_cells = 8;  // forces a much larger cell
  const PenetrationQuery a(m, cloud), b(m, cloud, coarse);
  EXPECT_GT(b.cell_size(), a.cell_size());
  PenetrationResult ra = a.make_result(), rb = b.make_result();
  a.evaluate(ws, ra);
  b.evaluate(ws, rb);
  EXPECT_EQ(ra.link_points, rb.link_points);
  EXPECT_EQ(ra.max_depth, rb.max_depth);
}
