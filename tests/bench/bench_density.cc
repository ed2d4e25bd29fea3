// Speed of kernel-density evaluation and sampling (Eqs. 2-7). The planner
// evaluates densities millions of times: per-query cost against a
// 5,000-kernel density is the figure that matters.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/density/kernel_density.h"
#include "core/density/vmf.h"

using namespace gengrasp;

namespace {

struct Query {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  float r[2];
};

// 5,000 kernels on the surface of a 12 x 8 x 20 cm box (an object-view model
// of a carton), frames from the faces, curvature-like descriptors; bandwidths
// of ObjectViewModelParams (5 mm, kappa 100, 5 1/m).
const KernelDensity& density5000() {
  static const KernelDensity d = [] {
    Rng rng(1);
    KernelDensity k(2);
    const Eigen::Vector3d half(0.06, 0.04, 0.10);
    for (int i = 0; i < 5000; ++i) {
      const int face = static_cast<int>(rng.index(6)), axis = face / 2;
      Eigen::Vector3d p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
      p[axis] = face % 2 ? 1 : -1;
      p = p.cwiseProduct(half);
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      R.col(2) = Eigen::Vector3d::Unit(axis) * (face % 2 ? 1 : -1);
      R.col(0) = R.col(2).unitOrthogonal();
      R.col(1) = R.col(2).cross(R.col(0));
      const float r[2] = {static_cast<float>(rng.normal(0, 3)), static_cast<float>(rng.normal(0, 1))};
      k.add(p + Eigen::Vector3d(0.4, 0.0, 0.7), Eigen::Quaterniond(R), r, 1.0);
    }
    k.finalize(KernelBandwidth{0.005, 100.0, 5.0});
    return k;
  }();
  return d;
}

// Queries near the surface (samples of the density, as the planner's would be).
const std::vector<Query>& queries() {
  static const std::vector<Query> qs = [] {
    Rng rng(2);
    std::vector<Query> v(4096);
    for (Query& q : v) density5000().sample(rng, &q.p, &q.q, q.r);
    return v;
  }();
  return qs;
}

}  // namespace

static void BM_Density5000LogPdf(benchmark::State& state) {
  const KernelDensity& d = density5000();
  const auto& qs = queries();
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ & 4095];
    benchmark::DoNotOptimize(d.log_pdf(q.p, q.q, q.r));
  }
}
BENCHMARK(BM_Density5000LogPdf);

static void BM_Density5000LogPdfPose(benchmark::State& state) {
  const KernelDensity& d = density5000();
  const auto& qs = queries();
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ & 4095];
    benchmark::DoNotOptimize(d.log_pdf_pose(q.p, q.q));
  }
}
BENCHMARK(BM_Density5000LogPdfPose);

static void BM_Density5000ExactNoIndex(benchmark::State& state) {
  const KernelDensity& d = density5000();
  const auto& qs = queries();
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& q = qs[i++ & 4095];
    benchmark::DoNotOptimize(d.log_pdf_exact(q.p, q.q, q.r));
  }
}
BENCHMARK(BM_Density5000ExactNoIndex)->Unit(benchmark::kMicrosecond);

static void BM_Density5000DescriptorMarginal(benchmark::State& state) {
  const KernelDensity& d = density5000();
  const auto& qs = queries();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(d.log_pdf_descriptor(qs[i++ & 4095].r));
}
BENCHMARK(BM_Density5000DescriptorMarginal)->Unit(benchmark::kMicrosecond);

static void BM_Density5000Sample(benchmark::State& state) {
  const KernelDensity& d = density5000();
  Rng rng(3);
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  float r[2];
  for (auto _ : state) {
    d.sample(rng, &p, &q, r);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_Density5000Sample);

static void BM_Density5000SampleGivenDescriptor(benchmark::State& state) {
  const KernelDensity& d = density5000();
  const auto& qs = queries();
  Rng rng(4);
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(d.sample_given_descriptor(qs[i++ & 4095].r, rng, &p, &q));
}
BENCHMARK(BM_Density5000SampleGivenDescriptor)->Unit(benchmark::kMicrosecond);

static void BM_VmfSampleKappa100(benchmark::State& state) {
  Rng rng(5);
  const Eigen::Quaterniond mu(0.5, 0.5, 0.5, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(sample_antipodal_vmf(mu, 100.0, rng));
}
BENCHMARK(BM_VmfSampleKappa100);
