// Forward kinematics against chains multiplied out by hand; joint-space helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/common/random.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "hand_test_util.h"
#include "../common/shared_data.h"

// Counts heap allocations while g_counting is set (replaces the global operator new for
// this test program). GCC cannot see that these malloc/free pairs match.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace gengrasp;

namespace {

Pose T(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
Pose R(const Eigen::Vector3d& axis, double angle) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return X;
}
Pose Rpy(double r, double p, double y) {
  return R(Eigen::Vector3d::UnitZ(), y) * R(Eigen::Vector3d::UnitY(), p) * R(Eigen::Vector3d::UnitX(), r);
}
void expect_pose_near(const Pose& a, const Pose& b, double tol, const std::string& what) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol) << what << "\n"
                                                                  << a.matrix() << "\nvs\n"
                                                                  << b.matrix();
}

const char* kChain = R"(
<link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
<link name="l4"/><link name="l5"/><link name="l6"/>
<joint name="rev" type="revolute"><parent link="base"/><child link="l1"/>
  <origin xyz="0.1 0 0.05" rpy="0 0 0.3"/><axis xyz="0 0 2"/>
  <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
<joint name="pri" type="prismatic"><parent link="l1"/><child link="l2"/>
  <origin xyz="0 0.2 0" rpy="1.5707963267948966 0 0"/><axis xyz="1 1 0"/>
  <limit lower="-0.1" upper="0.3" effort="1" velocity="1"/></joint>
<joint name="mim" type="revolute"><parent link="l2"/><child link="l3"/>
  <origin xyz="0 0 0.1" rpy="0.1 0.2 0.3"/><axis xyz="0 1 0"/>
  <mimic joint="rev" multiplier="-2" offset="0.25"/>
  <limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
<joint name="fix" type="fixed"><parent link="l3"/><child link="l4"/>
  <origin xyz="0.01 0.02 0.03" rpy="0 0.5 0"/></joint>
<joint name="cont" type="continuous"><parent link="l4"/><child link="l5"/>
  <origin xyz="0 0 0.02"/><axis xyz="1 0 0"/></joint>
<joint name="mim2" type="revolute"><parent link="l5"/><child link="l6"/>
  <origin xyz="0 0 0.01"/><axis xyz="0 0 1"/><mimic joint="mim" multiplier="0.5" offset="0.1"/>
  <limit lower="-5" upper="5" effort="1" velocity="1"/></joint>
)";

}  // namespace

TEST(Kinematics, ChainWithPrismaticMimicFixedContinuous) {
  test::TempDir dir("fk");
  const HandModel m = load_hand(dir.write("chain.urdf", test::robot(kChain)));
  ASSERT_EQ(m.num_dof(), 3);
  EXPECT_EQ(m.dof_names(), (std::vector<std::string>{"rev", "pri", "cont"}));
  const HandJoint& mim2 = m.joint(m.joint_index("mim2"));
  EXPECT_EQ(mim2.q_source, 0);  // the chain mim2 -> mim -> rev, flattened
  EXPECT_NEAR(mim2.q_multiplier, -1.0, 1e-15);
  EXPECT_NEAR(mim2.q_offset, 0.225, 1e-15);

  HandWorkspace ws = make_workspace(m);
  Rng rng(5);
  for (int n = 0; n < 50; ++n) {
    const Eigen::VectorXd q = Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-0.1, 0.3), rng.uniform(-4, 4));
    const Pose X_W = make_pose(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(),
                               rng.normal(), rng.normal());
    forward_kinematics(m, X_W, q, ws);
    const double mim = -2 * q[0] + 0.25;
    const Pose X1 = X_W * T(0.1, 0, 0.05) * Rpy(0, 0, 0.3) * R(Eigen::Vector3d::UnitZ(), q[0]);
    const Pose X2 = X1 * T(0, 0.2, 0) * Rpy(M_PI / 2, 0, 0) *
                    T(q[1] / std::sqrt(2.0), q[1] / std::sqrt(2.0), 0);
    const Pose X3 = X2 * T(0, 0, 0.1) * Rpy(0.1, 0.2, 0.3) * R(Eigen::Vector3d::UnitY(), mim);
    const Pose X4 = X3 * T(0.01, 0.02, 0.03) * Rpy(0, 0.5, 0);
    const Pose X5 = X4 * T(0, 0, 0.02) * R(Eigen::Vector3d::UnitX(), q[2]);
    const Pose X6 = X5 * T(0, 0, 0.01) * R(Eigen::Vector3d::UnitZ(), 0.5 * mim + 0.1);
    const Pose expected[] = {X_W, X1, X2, X3, X4, X5, X6};
    for (int l = 0; l < 7; ++l) expect_pose_near(ws.X_WL[l], expected[l], 1e-12, m.link(l).name);
    EXPECT_NEAR(ws.joint_position[m.joint_index("mim")], mim, 1e-15);
  }
}

TEST(Kinematics, AllegroFingerByHand) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  HandWorkspace ws = make_workspace(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16);
  q.head<4>() << 0.2, 0.5, 0.7, 0.4;
  const Pose X_W = make_pose(0.3, -0.2, 0.5, 0.9, 0.1, -0.3, 0.2);
  forward_kinematics(m, X_W, q, ws);
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Pose tip = X_W * T(0, 0.0435, -0.001542) * Rpy(-0.08726646255, 0, 0) *
                   R(Eigen::Vector3d::UnitZ(), q[0]) * T(0, 0, 0.0164) * R(y, q[1]) *
                   T(0, 0, 0.054) * R(y, q[2]) * T(0, 0, 0.0384) * R(y, q[3]) * T(0, 0, 0.0387);
  expect_pose_near(ws.X_WL[m.link_index("link_3.0_tip")], tip, 1e-12, "link_3.0_tip");
}

TEST(Kinematics, BundledHandFingertipsCurlTowardsThePalm) {
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dof());
  forward_kinematics(m, Pose::Identity(), q, ws);
  const int distal = m.link_index("index_distal");
  const Eigen::Vector3d straight = ws.X_WL[distal].translation();
  EXPECT_NEAR(straight.z(), 0.147 + 0.098 * std::cos(0.05), 1e-9);
  // Flexing moves the finger towards +x (out of the palm side) and down.
  q[m.dof_index("index_mcp")] = 0.8;
  q[m.dof_index("index_pip")] = 0.6;
  forward_kinematics(m, Pose::Identity(), q, ws);
  const Eigen::Vector3d bent = ws.X_WL[distal].translation();
  EXPECT_GT(bent.x(), 0.05);
  EXPECT_LT(bent.z(), straight.z() - 0.03);
  // The distal joint follows the middle one 1:1.
  EXPECT_NEAR(ws.joint_position[m.joint_index("index_dip")], 0.6, 1e-15);
}

TEST(Kinematics, BundledThumbOpposesTheIndexFinger) {
  // A pinch: some flexion of thumb and index brings the fingertips within a few millimetres.
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  const int thumb = m.link_index("thumb_distal"), index = m.link_index("index_distal");
  const Eigen::Vector3d tip(0, 0, 0.03);
  double best = 1e9;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.num_dof());
  for (double ta = -0.35; ta <= 0.7; ta += 0.15)
    for (double tm = 0; tm <= 1.5; tm += 0.15)
      for (double tp = 0; tp <= 1.5; tp += 0.25)
        for (double im = 0; im <= 1.5; im += 0.15)
          for (double ip = 0; ip <= 1.5; ip += 0.25) {
            q[m.dof_index("thumb_abduction")] = ta;
            q[m.dof_index("thumb_mcp")] = tm;
            q[m.dof_index("thumb_pip")] = tp;
            q[m.dof_index("index_mcp")] = im;
            q[m.dof_index("index_pip")] = ip;
            forward_kinematics(m, Pose::Identity(), q, ws);
            best = std::min(best, (ws.X_WL[thumb] * tip - ws.X_WL[index] * tip).norm());
          }
  // Tip spheres have radius 11.5 mm: touching centres are 23 mm apart.
  EXPECT_LT(best, 0.03);
}

TEST(Kinematics, ForwardKinematicsAllocatesNothing) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  HandWorkspace ws = make_workspace(m);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(16, 0.3);
  const Pose X_W = make_pose(0.1, 0.2, 0.3, 1, 0, 0, 0);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 100; ++i) forward_kinematics(m, X_W, q, ws);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(Kinematics, WristPoseForLinkInvertsForwardKinematics) {
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  Rng rng(8);
  for (int n = 0; n < 20; ++n) {
    Eigen::VectorXd q(m.num_dof());
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(m.lower_limits()[i], m.upper_limits()[i]);
    const int link = 1 + static_cast<int>(rng.index(m.num_links() - 1));
    const Pose X_WL = make_pose(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(),
                                rng.normal(), rng.normal());
    const Pose X_WH = wrist_pose_for_link(m, link, X_WL, q, ws);
    forward_kinematics(m, X_WH, q, ws);
    expect_pose_near(ws.X_WL[link], X_WL, 1e-12, m.link(link).name);
  }
}

// Placing a few links needs only their ancestors' joints, and gives exactly the
// poses full forward kinematics gives them.
TEST(Kinematics, PlacingSomeLinksMatchesFullKinematics) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandModel m = load_hand(test::allegro_path());
  HandWorkspace full = make_workspace(m), part = make_workspace(m);
  Rng rng(12);
  for (int n = 0; n < 10; ++n) {
    std::vector<int> links;
    for (int k = 0; k < 3; ++k) links.push_back(1 + static_cast<int>(rng.index(m.num_links() - 1)));
    const std::vector<int> joints = joints_placing(m, links);
    EXPECT_LT(joints.size(), m.joints().size());
    EXPECT_TRUE(std::is_sorted(joints.begin(), joints.end()));
    Eigen::VectorXd q(m.num_dof());
    for (int i = 0; i < q.size(); ++i) q[i] = rng.uniform(m.lower_limits()[i], m.upper_limits()[i]);
    const Pose X_W = make_pose(rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(), rng.normal(),
                               rng.normal());
    forward_kinematics(m, X_W, q, full);
    forward_kinematics_of(m, joints, X_W, q, part);
    for (int l : links) {
      EXPECT_TRUE(part.X_WL[l].matrix() == full.X_WL[l].matrix()) << m.link(l).name;
      // Every joint placing the link is listed: its parent chain up to the wrist.
      for (int c = l; c != 0; c = m.joints()[c - 1].parent_link)
        EXPECT_TRUE(std::binary_search(joints.begin(), joints.end(), c - 1)) << m.link(c).name;
    }
  }
}

TEST(Kinematics, JointTransformMatchesTheChain) {
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(m.num_dof(), 0.2);
  forward_kinematics(m, Pose::Identity(), q, ws);
  for (const HandJoint& j : m.joints())
    expect_pose_near(ws.X_WL[j.parent_link] * joint_transform(j, ws.joint_position[&j - &m.joints()[0]]),
                     ws.X_WL[j.child_link], 1e-12, j.name);
}

TEST(JointSpace, DistancesWrapContinuousJointsOnly) {
  test::TempDir dir("js");
  const HandModel m = load_hand(dir.write("chain.urdf", test::robot(kChain)));
  EXPECT_EQ(m.dof_wraps(), (std::vector<bool>{false, false, true}));
  EXPECT_NEAR(m.lower_limits()[2], -M_PI, 1e-15);
  const Eigen::Vector3d a(1.0, 0.1, 3.1), b(-1.0, 0.0, -3.1);
  const Eigen::VectorXd d = joint_difference(m, a, b);
  EXPECT_NEAR(d[0], 2.0, 1e-15);
  EXPECT_NEAR(d[1], 0.1, 1e-15);
  EXPECT_NEAR(d[2], 6.2 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(joint_distance_squared(m, a, b), d.squaredNorm(), 1e-12);
  EXPECT_NEAR(joint_distance(m, a, b), d.norm(), 1e-12);
  const Eigen::VectorXd c = clamp_to_limits(m, Eigen::Vector3d(3.0, -1.0, 7.0));
  EXPECT_EQ(c[0], 2.0);
  EXPECT_EQ(c[1], -0.1);
  EXPECT_NEAR(c[2], 7.0 - 2 * M_PI, 1e-12);
  EXPECT_TRUE(within_limits(m, c));
  EXPECT_FALSE(within_limits(m, Eigen::Vector3d(2.1, 0, 0)));
  EXPECT_TRUE(within_limits(m, Eigen::Vector3d(2.1, 0, 0), 0.2));
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);  // the rest needs the Allegro hand
  const HandModel allegro = load_hand(test::allegro_path());
  const Eigen::VectorXd ref = reference_configuration(allegro);
  EXPECT_NEAR(ref[12], 0.263, 1e-12);  // the thumb's rotation cannot be 0
  EXPECT_EQ(ref[0], 0.0);
}

TEST(Kinematics, WrongArgumentSizesAreCaughtInEveryBuild) {
  // Issue 20: the size checks were asserts, gone in Release (-DNDEBUG) where this test runs.
  const HandModel m = load_hand(test::bundled_hand_path());
  HandWorkspace ws = make_workspace(m);
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(m.num_dof() - 1);
  try {
    forward_kinematics(m, Pose::Identity(), short_q, ws);
    FAIL() << "forward kinematics took a q of the wrong size";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("forward_kinematics: q has size " + std::to_string(m.num_dof() - 1) +
                                         ", expected " + std::to_string(m.num_dof())),
              std::string::npos)
        << e.what();
  }
  HandWorkspace empty;
  EXPECT_THROW_MESSAGE(forward_kinematics(m, Pose::Identity(), reference_configuration(m), empty), std::logic_error, "link poses has size 0, expected 21");
}

// Joint values read from demonstrations and teaching specs are bounded (issue 19): a value far
// outside its limits, or not finite, names the file and the joint.
TEST(HandModel, JointVectorRefusesValuesFarOutsideTheLimits) {
  const HandModel m = load_hand(test::bundled_hand_path());
  const std::string j = m.dof_names()[0];
  const double hi = m.upper_limits()[0];
  EXPECT_NEAR(joint_vector(m, {{j, hi + 0.4}}, "demo.json")[0], hi + 0.4, 1e-12);  // within the slack
  for (double bad : {hi + 0.6, 1e300, std::nan("")}) {
    try {
      joint_vector(m, {{j, bad}}, "demo.json");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("demo.json"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find(j), std::string::npos);
      EXPECT_LT(std::string(e.what()).size(), 200u) << "a huge value is printed in short form";
    }
  }
  EXPECT_TRUE(joint_value_in_range(m, 0, hi + 0.4));
  EXPECT_FALSE(joint_value_in_range(m, 0, hi + 0.4, 1e-6));  // a stricter reader's slack
  EXPECT_NE(joint_range_message(m, 0, 1e300).find("1e+300"), std::string::npos);
}
