// The object-view model (Eq. 8) from a view's surface features.
#include <gtest/gtest.h>

#include <cmath>

#include "../expect_error.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/view_prep.h"
#include "core/common/error.h"
#include "core/density/object_view_model.h"
#include "../common/shared_data.h"

using namespace gengrasp;

namespace {

PointCloud hemisphere(double R) {
  PointCloud c;
  for (double th = 0.05; th < 1.5; th += 0.04)
    for (double ph = 0; ph < 6.28; ph += 0.04 / std::sin(th))
      c.points.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), R * std::cos(th));
  make_unorganised(c);
  c.X_WC.translation() = Eigen::Vector3d(0, 0, 1);
  return c;
}
}  // namespace

TEST(ObjectViewModel, EqualWeightKernelsAtTheFeatures) {
  const PointCloud view = hemisphere(0.05);
  const ObjectViewModel m = build_object_view_model(view, FeatureParams{});
  const std::size_t n = m.features.size();
  ASSERT_GT(n, 500u);
  ASSERT_EQ(m.density.size(), n);
  EXPECT_EQ(m.density.descriptor_dim(), 2);
  for (std::size_t j = 0; j < m.density.size(); j += 37) {
    EXPECT_NEAR(m.density.weight(j), 1.0 / n, 1e-15);  // Eq. 8: w = 1 / N
    const SurfaceFeature& f = m.features.points[m.density.source_index(j)];
    EXPECT_EQ(m.density.position(j), f.p);
    EXPECT_NEAR(std::abs(m.density.orientation(j).dot(f.q)), 1.0, 1e-12);
  }
  // The density is highest on the surface, with the surface's frame and descriptor.
  const SurfaceFeature& f = m.features.points[n / 2];
  const float r[2] = {static_cast<float>(f.k1), static_cast<float>(f.k2)};
  const double on = m.density.log_pdf(f.p, f.q, r);
  EXPECT_GT(on, m.density.log_pdf(f.p + 0.01 * f.normal(), f.q, r));
  const Eigen::Quaterniond turned = f.q * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  EXPECT_GT(on, m.density.log_pdf(f.p, turned, r));
  const float other[2] = {r[0] + 10, r[1] - 10};
  EXPECT_GT(on, m.density.log_pdf(f.p, f.q, other));
  EXPECT_THROW_MESSAGE(build_object_view_model(SurfaceFeatures{}), InputError, "the view has no surface features");
}

TEST(ObjectViewModel, FromTheRealScanWithFpfh) {
  GENGRASP_REQUIRE_SHARED(testdata::kMilkScan);
  ViewPrepParams p;
  p.workspace = parse_workspace("-0.6,-0.5,0.4,0.6,0.3,1.2", "--workspace");
  const PreparedView v = prepare_view(load_cloud(testdata::shared_path(testdata::kMilkScan)), p);
  FeatureParams fp;
  fp.descriptor = DescriptorKind::kFpfh;
  const ObjectViewModel m = build_object_view_model(v.object, fp);
  EXPECT_EQ(m.density.descriptor_dim(), 33);
  EXPECT_EQ(m.density.bandwidth().sigma_r, ObjectViewModelParams{}.sigma_r_fpfh);
  Rng rng(1);
  for (int i = 0; i < 50; ++i) {
    Eigen::Vector3d q_p;
    Eigen::Quaterniond q_q;
    float r[33];
    m.density.sample(rng, &q_p, &q_q, r);
    EXPECT_TRUE(std::isfinite(m.density.log_pdf(q_p, q_q, r)));
    EXPECT_TRUE(std::isfinite(m.density.log_pdf_descriptor(r)));
  }
}
