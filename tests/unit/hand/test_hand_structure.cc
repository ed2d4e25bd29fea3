// Which way the palm faces and which chain is the thumb (core/hand/hand_structure.h),
// found from the kinematics: by name on the bundled hand, by motion on the Allegro hand
// (whose links are numbered).
#include <gtest/gtest.h>

#include "core/hand/hand_structure.h"
#include "hand_test_util.h"

using namespace gengrasp;

TEST(HandStructure, TheBundledHandsPalmFacesPlusXAndItsThumbIsNamed) {
  const HandModel m = load_hand(test::bundled_hand_path());
  const HandStructure s = hand_structure(m);
  ASSERT_EQ(s.chains.size(), 5u);
  ASSERT_GE(s.thumb, 0);
  EXPECT_EQ(s.chains[static_cast<std::size_t>(s.thumb)].name, "thumb_base");
  EXPECT_TRUE(s.thumb_named);
  EXPECT_EQ(s.chains[static_cast<std::size_t>(s.thumb)].dofs.size(), 3u);
  EXPECT_EQ(m.link(s.chains[1].tip).name, "index_distal");
  // Its demonstrations back the wrist off along -x: the palm faces +x.
  EXPECT_GT(s.palm_normal_H.dot(Eigen::Vector3d::UnitX()), 0.9);
  EXPECT_NEAR(s.palm_normal_H.norm(), 1.0, 1e-12);
}

TEST(HandStructure, TheAllegroThumbIsTheChainThatClosesAgainstTheOthers) {
  GENGRASP_REQUIRE_SHARED(testdata::kAllegroUrdf);
  const HandStructure s = hand_structure(load_hand(test::allegro_path()));
  ASSERT_EQ(s.chains.size(), 4u);
  ASSERT_GE(s.thumb, 0);
  EXPECT_FALSE(s.thumb_named);
  EXPECT_EQ(s.chains[static_cast<std::size_t>(s.thumb)].name, "link_12.0");  // joints 12-15: the Allegro's thumb
  for (const FingerChain& c : s.chains) EXPECT_EQ(c.dofs.size(), 4u);
}
