// The one thread pool (core/common/parallel.h): every index once, whatever the threads; the
// thread index stays in range (workspaces); an item's exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/common/parallel.h"

using namespace gengrasp;

TEST(Parallel, EveryIndexOnceWhateverTheThreadsAndBlocks) {
  for (int threads : {1, 2, 3, 8})
    for (std::size_t block : {1u, 7u, 64u}) {
      const std::size_t n = 1000;
      std::vector<std::atomic<int>> hits(n);
      std::atomic<bool> thread_in_range{true};
      parallel::for_each_index(n, threads, [&](std::size_t i, std::size_t t) {
        hits[i]++;
        if (t >= static_cast<std::size_t>(threads)) thread_in_range = false;
      }, block);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i << " threads " << threads << " block " << block;
      EXPECT_TRUE(thread_in_range.load());
    }
}

TEST(Parallel, NothingToDoAndMoreThreadsThanItems) {
  int calls = 0;
  parallel::for_each_index(0, 4, [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
  std::vector<std::atomic<int>> hits(3);
  parallel::for_each_index(3, 16, [&](std::size_t i, std::size_t) { hits[i]++; });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(Parallel, AnItemsExceptionReachesTheCaller) {
  std::atomic<int> done{0};
  try {
    parallel::for_each_index(500, 2, [&](std::size_t i, std::size_t) {
      if (i == 123) throw std::runtime_error("item 123 failed");
      done++;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 123 failed");
  }
  EXPECT_LT(done.load(), 500);
}

TEST(Parallel, AChunksExceptionReachesTheCallerAfterEveryChunkRan) {
  // Thrown on a worker thread, it used to end the program (std::terminate).
  for (int threads : {1, 2, 3}) {
    std::atomic<std::size_t> covered{0};
    try {
      parallel::for_chunks(300, threads, [&](std::size_t b, std::size_t e) {
        covered += e - b;
        if (b <= 250 && 250 < e) throw std::runtime_error("chunk with 250 failed");
      });
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk with 250 failed");
    }
    EXPECT_EQ(covered.load(), 300u) << threads << " threads";
  }
}

TEST(Parallel, WorkerCountIsBetweenOneAndTheItems) {
  EXPECT_EQ(parallel::worker_count(4, 2), 2);
  EXPECT_EQ(parallel::worker_count(4, 0), 1);
  EXPECT_EQ(parallel::worker_count(3, 100), 3);
  EXPECT_GE(parallel::worker_count(0, 100), 1);
}
