#include <benchmark/benchmark.h>

#include "core/common/random.h"

static void BM_RngNormal(benchmark::State& state) {
  gengrasp::Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(rng.normal());
}
BENCHMARK(BM_RngNormal);
