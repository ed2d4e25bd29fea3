// INTERNAL to core/cloud: split [0, n) into contiguous chunks over threads.
// Each index is processed exactly once whatever the thread count, so results
// written per index do not depend on it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace gengrasp::parallel {

// Threads to use: `requested` (> 0) or all hardware threads; one for small jobs.
inline int thread_count(int requested, std::size_t work, std::size_t min_work = 2000) {
  int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  if (n < 1 || work < min_work) n = 1;
  return n;
}

// Calls f(begin, end) on `threads` threads over chunks covering [0, n).
template <class F>
void for_chunks(std::size_t n, int threads, F&& f) {
  if (threads <= 1 || n < 2) {
    f(std::size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (int t = 0; t < threads; ++t) {
    const std::size_t b = std::min(n, t * chunk), e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back([&f, b, e] { f(b, e); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace gengrasp::parallel
