// Speed of loading, preparing and featurising a 640x480 view (the real scan).
// Target (issue 4): one view's features, after downsampling, under 0.5 s on 2 cores.
#include <benchmark/benchmark.h>

#include "core/cloud/cloud_filters.h"
#include "core/cloud/cloud_io.h"
#include "core/cloud/features.h"
#include "core/cloud/view_prep.h"

using namespace gengrasp;

namespace {

const char* kScan = GENGRASP_SHARED_DIR "/assets/scans/milk_cartoon_all_small_clorox.pcd";
const char* kWorkspace = "-0.6,-0.5,0.4,0.6,0.3,1.2";

const PointCloud& scan() {
  static const PointCloud c = load_cloud(kScan);
  return c;
}

// The whole view (walls and floor included) on the default 5 mm voxel grid.
const PointCloud& downsampled_view() {
  static const PointCloud c = voxel_downsample(scan(), ViewPrepParams{}.voxel_size);
  return c;
}

const PointCloud& object() {
  static const PointCloud c = [] {
    ViewPrepParams p;
    p.workspace = parse_workspace(kWorkspace, "workspace");
    return prepare_view(scan(), p).object;
  }();
  return c;
}

void features(benchmark::State& state, const PointCloud& cloud, DescriptorKind kind) {
  FeatureParams p;
  p.descriptor = kind;
  std::size_t n = 0;
  for (auto _ : state) n = compute_features(cloud, p).size();
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["features"] = static_cast<double>(n);
}

}  // namespace

static void BM_LoadScanBinaryCompressed(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(load_cloud(kScan).size());
}
BENCHMARK(BM_LoadScanBinaryCompressed)->Unit(benchmark::kMillisecond);

static void BM_PrepareViewWithWorkspace(benchmark::State& state) {
  ViewPrepParams p;
  p.workspace = parse_workspace(kWorkspace, "workspace");
  for (auto _ : state) benchmark::DoNotOptimize(prepare_view(scan(), p).object.size());
}
BENCHMARK(BM_PrepareViewWithWorkspace)->Unit(benchmark::kMillisecond);

static void BM_FeaturesViewCurvature(benchmark::State& state) {
  features(state, downsampled_view(), DescriptorKind::kCurvature);
}
BENCHMARK(BM_FeaturesViewCurvature)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_FeaturesViewFpfh(benchmark::State& state) {
  features(state, downsampled_view(), DescriptorKind::kFpfh);
}
BENCHMARK(BM_FeaturesViewFpfh)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_FeaturesObjectCurvature(benchmark::State& state) {
  features(state, object(), DescriptorKind::kCurvature);
}
BENCHMARK(BM_FeaturesObjectCurvature)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_FeaturesObjectFpfh(benchmark::State& state) {
  features(state, object(), DescriptorKind::kFpfh);
}
BENCHMARK(BM_FeaturesObjectFpfh)->Unit(benchmark::kMillisecond)->UseRealTime();
