// `model info --clusters` (core/learning/cluster_report.h): each member's distance to
// its exemplar recovered from the weights of Eq. 24, the members' origins, outliers.
#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/common/error.h"
#include "core/learning/cluster_report.h"

using namespace gengrasp;

namespace {

// Two prototypes: one of three members at distances 0, 0.2 and 0.7 (xi = 2), one of a single model.
GraspModel two_clusters() {
  GraspModel m;
  m.link_names = {"palm", "finger_a", "finger_b"};
  m.demonstrations = {{"pinch", "", ""}, {"power-edge", "", ""}};
  m.params = {{"prototype", {{"xi", 2.0}}}};
  const int links[4] = {1, 2, 1, 0}, grasps[4] = {0, 0, 1, 1}, views[4] = {3, 3, 0, 2};
  for (int i = 0; i < 4; ++i) {
    ContactModel c;
    c.link = links[i];
    c.grasp = grasps[i];
    c.view = views[i];
    m.contact_models.push_back(c);
  }
  ContactPrototype a;
  a.exemplar = 1;
  a.members = {0, 1, 2};
  const double d[3] = {0.2, 0.0, 0.7};
  double z = 0.0;
  for (double di : d) z += std::exp(-2.0 * di);
  for (double di : d) a.member_weights.push_back(std::exp(-2.0 * di) / z);
  ContactPrototype b;
  b.exemplar = 3;
  b.members = {3};
  b.member_weights = {1.0};
  m.prototypes = {a, b};
  return m;
}

}  // namespace

TEST(ClusterReport, DistancesFromTheWeightsOfEq24AndTheMembersOrigins) {
  const std::vector<ClusterSummary> r = cluster_report(two_clusters());
  ASSERT_EQ(r.size(), 2u);
  const ClusterSummary& c = r[0];
  EXPECT_EQ(c.link, "finger_b");  // the exemplar's
  ASSERT_EQ(c.members.size(), 3u);
  EXPECT_TRUE(c.members[0].exemplar);  // the exemplar first, then by distance
  EXPECT_EQ(c.members[0].model, 1);
  EXPECT_NEAR(c.members[0].distance, 0.0, 1e-12);
  EXPECT_EQ(c.members[1].model, 0);
  EXPECT_NEAR(c.members[1].distance, 0.2, 1e-12);
  EXPECT_EQ(c.members[1].demonstration, "pinch");
  EXPECT_EQ(c.members[1].view, 3);
  EXPECT_EQ(c.members[1].link, "finger_a");
  EXPECT_NEAR(c.members[2].distance, 0.7, 1e-12);
  EXPECT_EQ(c.members[2].demonstration, "power-edge");
  EXPECT_FALSE(c.members[1].outlier);
  EXPECT_TRUE(c.members[2].outlier);  // past half the cap
  EXPECT_EQ(c.outliers, 1);
  EXPECT_EQ(c.links, 2);
  EXPECT_EQ(c.demonstrations, 2);
  EXPECT_NEAR(c.farthest, 0.7, 1e-12);
  EXPECT_EQ(r[1].members.size(), 1u);
  EXPECT_EQ(r[1].outliers, 0);
  ClusterReportParams strict;
  strict.outlier_distance = 0.1;
  EXPECT_EQ(cluster_report(two_clusters(), strict)[0].outliers, 2);
}

TEST(ClusterReport, APrototypeThatDoesNotFitTheModelIsAnInputError) {
  GraspModel m = two_clusters();
  m.prototypes[0].members.push_back(99);
  m.prototypes[0].member_weights.push_back(0.1);
  EXPECT_THROW_MESSAGE(cluster_report(m), InputError, "member 99 is not a contact model");
  m = two_clusters();
  m.prototypes[1].member_weights.clear();
  EXPECT_THROW_MESSAGE(cluster_report(m), InputError, "exemplar or member weights do not fit");
}
