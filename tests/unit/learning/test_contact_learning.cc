#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/hand/kinematics.h"
#include "core/learning/contact_selection.h"
#include "core/learning/model_distance.h"
#include "core/learning/prototype.h"
#include "core/learning/receptive_field.h"
#include "learning_fixture.h"

using namespace gengrasp;
using namespace gengrasp::testing;

TEST(ReceptiveField, LinkTouchingAPlane) {
  const HandModel hand = load_hand(gripper_urdf_path());
  const int finger = hand.link_index("finger_a");
  // The finger's box spans x in [-0.005, 0.005] of its frame; put the frame so
  // that the box's -x face lies on the plane x = 0 of the world.
  const Pose X_WL = make_pose(0.005, 0, 0.06, 1, 0, 0, 0);
  ReceptiveFieldParams p;
  for (double d : {0.0, 0.002, 0.005, 0.0099}) {
    const double F = receptive_field_weight(hand.surface(finger), X_WL, {-d, 0, 0.03}, p);
    EXPECT_NEAR(F, std::exp(-50.0 * d * d), 1e-9) << d;
  }
  EXPECT_EQ(receptive_field_weight(hand.surface(finger), X_WL, {-0.0101, 0, 0.03}, p), 0.0);
  // Beside the link's end (beyond its extent along z) the distance is to the edge.
  const double F = receptive_field_weight(hand.surface(finger), X_WL, {-0.003, 0, -0.004}, p);
  EXPECT_NEAR(F, std::exp(-50.0 * (0.003 * 0.003 + 0.004 * 0.004)), 1e-9);
  // Inside the link volume counts, at its distance to the surface.
  EXPECT_NEAR(receptive_field_weight(hand.surface(finger), X_WL, {0.002, 0, 0.03}, p),
              std::exp(-50.0 * 0.002 * 0.002), 1e-9);
  p.count_inside = false;
  EXPECT_EQ(receptive_field_weight(hand.surface(finger), X_WL, {0.002, 0, 0.03}, p), 0.0);
}

TEST(ContactSelection, HandComputedThresholds) {
  // 2 links, 1 grasp, 2 views: normalised norm = 2 * 2 * 1 * norm / total, total = 10.
  std::vector<NormEntry> e = {{0, 0, 0, 4.0}, {1, 0, 0, 0.4}, {0, 1, 0, 5.0}, {1, 1, 0, 0.6}};
  SelectionParams p;
  p.eta = 0.2;
  p.zeta = 0;
  // 0.4 -> 0.16 < 0.2 dropped; 0.6 -> 0.24 kept.
  auto r = select_contact_models(e, 2, {2}, p);
  EXPECT_EQ(r.hypothesis, std::vector<char>({1, 0, 1, 1}));
  EXPECT_EQ(r.kept, std::vector<char>({1, 0, 1, 1}));
  // zeta = 1: view 0 has one hypothesis (not more than 1) and goes entirely.
  p.zeta = 1;
  r = select_contact_models(e, 2, {2}, p);
  EXPECT_EQ(r.kept, std::vector<char>({0, 0, 1, 1}));
  EXPECT_EQ(r.kept_count, 2);
}


// zeta_fallback: a grasp none of whose views passes zeta keeps the views passing the fallback;
// a grasp with a view that passes zeta keeps Eq. 16 as written.
TEST(ContactSelection, AGraspNoViewOfWhichPassesUsesTheFallback) {
  // 3 links, 2 grasps of 2 views. Grasp 0: views with 3 and 1 models; grasp 1: 2 and 1.
  std::vector<NormEntry> e = {{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}, {0, 1, 0, 1},
                              {0, 0, 1, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}};
  SelectionParams p;
  p.eta = 0.0;
  p.zeta = 2;
  auto r = select_contact_models(e, 3, {2, 2}, p);
  EXPECT_EQ(r.kept, std::vector<char>({1, 1, 1, 0, 0, 0, 0}));  // grasp 1 lost whole
  p.zeta_fallback = 1;
  r = select_contact_models(e, 3, {2, 2}, p);
  EXPECT_EQ(r.kept, std::vector<char>({1, 1, 1, 0, 1, 1, 0}));  // grasp 1's view 0 (2 > 1); grasp 0 unchanged
  p.zeta_fallback = 0;
  r = select_contact_models(e, 3, {2, 2}, p);
  EXPECT_EQ(r.kept, std::vector<char>({1, 1, 1, 0, 1, 1, 1}));
}
TEST(ContactModels, KernelsLieAtTheLinkSurface) {
  const LearningWorld w = make_learning_world(1);
  HandWorkspace ws = make_workspace(w.hand);
  Eigen::VectorXd q(2);
  q << 0.01, 0.01;
  forward_kinematics(w.hand, w.demos[0].grasp().X_WH, q, ws);
  const int finger = w.hand.link_index("finger_a");
  const ContactModel m = learn_contact_model(w.hand.surface(finger), ws.X_WL[finger],
                                             w.views[0][0].features, {});
  ASSERT_GT(m.density.size(), 50u);
  EXPECT_GT(m.norm, 0.9 * m.density.size());  // weights are nearly flat within delta
  size_t facing = 0;
  for (size_t i = 0; i < m.patch.size(); ++i) {
    const double d = w.hand.surface(finger).signed_distance(m.patch.p_L[i].cast<double>());
    EXPECT_LT(std::abs(d), 0.0101);
    facing += m.patch.n_L[i].x() > 0.9f;
  }
  // Most of the surface in the field is the cube face the finger touches, whose
  // normal is the link's +x; the rest lies on the top face and its edge.
  EXPECT_GT(facing, m.patch.size() * 6 / 10);
}

TEST(ModelDistance, Eqs18To22) {
  SurfacePatch a, b;
  a.p_L = {{0, 0, 0}, {0.01, 0, 0}};
  a.n_L = {{0, 0, 1}, {0, 0, 1}};
  b.p_L = {{0, 0, 0.002}};
  b.n_L = {{0, 1, 0}};
  a.build_index(0.01), b.build_index(0.01);
  ModelDistanceParams p;
  // d_k((0,0,0), (0,0,0.002)) = 4e-6 + 0.01 * (1 - 0).
  EXPECT_NEAR(kernel_distance(a.p_L[0], a.n_L[0], b.p_L[0], b.n_L[0], p), 4e-6 + 0.01, 1e-12);
  // From a's second kernel b's point is 1.02 cm away: beyond the search radius, so capped.
  EXPECT_NEAR(kernel_to_patch_distance(a.p_L[1], a.n_L[1], b, p), p.cap(), 1e-12);
  const double dab = patch_divergence(a, b, p), dba = patch_divergence(b, a, p);
  EXPECT_NEAR(dab, 0.5 * ((4e-6 + 0.01) + p.cap()), 1e-9);
  EXPECT_NEAR(dba, 4e-6 + 0.01, 1e-9);
  EXPECT_NEAR(patch_distance(a, b, p), std::max(dab, dba), 1e-15);
  const Eigen::MatrixXd D = all_pairs_distances({&a, &b, &a}, p);
  EXPECT_NEAR(D(0, 1), patch_distance(a, b, p), 1e-15);
  EXPECT_NEAR(D(0, 2), 0.0, 1e-15);
  EXPECT_TRUE(D.isApprox(D.transpose()));
}

// The fast all-pairs loop (packed cells, bounding-box skips) gives the values
// of the reference patch_divergence for every ordered pair, on patches that
// overlap, touch and lie far apart, including an empty one.
TEST(ModelDistance, AllPairsMatchesTheReferenceDivergence) {
  Rng rng(11);
  std::vector<SurfacePatch> patches(9);
  for (size_t m = 0; m + 1 < patches.size(); ++m) {
    const Eigen::Vector3f centre(0.012f * static_cast<float>(m % 4), 0.0f, m >= 4 ? 0.05f : 0.0f);
    for (int k = 0; k < 150; ++k) {
      patches[m].p_L.push_back(centre + Eigen::Vector3f(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01),
                                                        rng.uniform(-0.002, 0.002)));
      patches[m].n_L.push_back(Eigen::Vector3f(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 1.0f).normalized());
    }
  }
  std::vector<const SurfacePatch*> ptrs;
  for (auto& p : patches) p.build_index(0.01), ptrs.push_back(&p);
  ModelDistanceParams params;
  params.threads = 2;
  const Eigen::MatrixXd S = all_pairs_distances(ptrs, params);
  for (size_t i = 0; i < patches.size(); ++i)
    for (size_t j = 0; j < patches.size(); ++j) {
      if (i == j) continue;
      EXPECT_NEAR(S(i, j), patch_distance(patches[i], patches[j], params), 1e-15) << i << ", " << j;
    }
}

TEST(Prototypes, WeightsFollowEq24AndMixtureIsExact) {
  const LearningWorld w = make_learning_world(1);
  HandWorkspace ws = make_workspace(w.hand);
  Eigen::VectorXd q(2);
  q << 0.01, 0.01;
  forward_kinematics(w.hand, w.demos[0].grasp().X_WH, q, ws);
  std::vector<ContactModel> models;
  for (const char* name : {"finger_a", "finger_b"}) {
    const int l = w.hand.link_index(name);
    models.push_back(learn_contact_model(w.hand.surface(l), ws.X_WL[l], w.views[0][0].features, {}));
  }
  PrototypeParams pp;
  Rng rng(1);
  const double scale = 0.01;
  const ContactPrototype p = make_prototype(models, 0, {0, 1}, {0.0, 0.005}, scale, pp, rng);
  const double w1 = std::exp(-0.5);
  EXPECT_NEAR(p.member_weights[0], 1.0 / (1.0 + w1), 1e-12);
  EXPECT_NEAR(p.member_weights[1], w1 / (1.0 + w1), 1e-12);
  EXPECT_EQ(p.density.size(), models[0].density.size() + models[1].density.size());
  // Over the mixture's support, pdf = sum_k P(k) pdf_k (Eq. 23).
  for (size_t i = 0; i < 20; ++i) {
    const size_t j = i * 7 % models[0].density.size();
    const auto& x = models[0].density;
    const double mix = p.member_weights[0] * x.pdf(x.position(j), x.orientation(j), x.descriptor(j)) +
                       p.member_weights[1] * models[1].density.pdf(x.position(j), x.orientation(j), x.descriptor(j));
    EXPECT_NEAR(p.density.pdf(x.position(j), x.orientation(j), x.descriptor(j)) / mix, 1.0, 1e-3);
  }
}
