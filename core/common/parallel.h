// The project's one way to run work on threads (issue 20: five hand-rolled pools became this).
// Every index is processed exactly once whatever the thread count, and each item's result is
// written by the item alone (its own random stream, the thread's own workspace), so results do
// not depend on the number of threads or on which thread ran what.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace gengrasp::parallel {

// Threads to use: `requested` (> 0) or all hardware threads; one for jobs under `min_work`
// items.
inline int thread_count(int requested, std::size_t work, std::size_t min_work = 2000) {
  int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  if (n < 1 || work < min_work) n = 1;
  return n;
}

// Threads for `work` items that each take a while: `requested` (> 0) or all hardware threads,
// at most one per item, at least one.
inline int worker_count(int requested, std::size_t work) {
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int t = requested > 0 ? requested : hw;
  return std::max(1, std::min<int>(t, static_cast<int>(std::max<std::size_t>(work, 1))));
}

// Calls f(begin, end) on `threads` threads over contiguous chunks covering [0, n). The first
// exception a chunk throws (in chunk order) is rethrown here once every thread has finished.
template <class F>
void for_chunks(std::size_t n, int threads, F&& f) {
  if (threads <= 1 || n < 2) {
    f(std::size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    const std::size_t b = std::min(n, t * chunk), e = std::min(n, b + chunk);
    std::exception_ptr* error = &errors[static_cast<std::size_t>(t)];
    if (b < e)
      pool.emplace_back([&f, b, e, error] {
        try {
          f(b, e);
        } catch (...) {
          *error = std::current_exception();
        }
      });
  }
  for (auto& th : pool) th.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

// Calls f(i, t) for every i in [0, n) on up to `threads` threads (t in [0, threads): the
// thread's index, for its workspace), handing out blocks of `block` items to whichever thread
// is free; the calling thread is thread 0. The first exception an item throws is rethrown
// here once every thread has stopped (the others stop taking items).
template <class F>
void for_each_index(std::size_t n, int threads, F&& f, std::size_t block = 1) {
  block = std::max<std::size_t>(block, 1);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::atomic_flag error_taken = ATOMIC_FLAG_INIT;
  auto run = [&](std::size_t t) {
    for (std::size_t b = next.fetch_add(block); b < n && !failed.load(); b = next.fetch_add(block)) {
      for (std::size_t i = b, e = std::min(n, b + block); i < e; ++i) {
        try {
          f(i, t);
        } catch (...) {
          if (!error_taken.test_and_set()) error = std::current_exception();
          failed = true;
          return;
        }
      }
    }
  };
  const std::size_t T = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)),
                                              std::max<std::size_t>(1, (n + block - 1) / block));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < T; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gengrasp::parallel
