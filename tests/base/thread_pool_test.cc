// The thread pool (src/base/thread_pool.cc): every index is visited exactly once, in contiguous
// slices that depend only on the thread count, and the pool is reusable; share() hands out its
// items one at a time to whichever thread is free.
#include "sinav/base/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace sinav {
namespace {

TEST(ThreadPool, EveryIndexOnceInContiguousSlices) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    ASSERT_EQ(pool.num_threads(), threads);
    for (int n : {0, 1, 2, 7, 100}) {
      std::vector<int> visits(n, 0), worker_of(n, -1);
      pool.parallel_for(n, [&](int begin, int end, int worker) {
        for (int i = begin; i < end; ++i) {
          ++visits[i];
          worker_of[i] = worker;
        }
      });
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(visits[i], 1) << "n " << n << " index " << i;
        ASSERT_GE(worker_of[i], 0);
        ASSERT_LT(worker_of[i], threads);
        if (i > 0) {
          ASSERT_GE(worker_of[i], worker_of[i - 1]) << "slices are contiguous";
        }
      }
      // The same n gives the same slices on every call.
      std::vector<int> again(n, -1);
      pool.parallel_for(n, [&](int begin, int end, int worker) {
        for (int i = begin; i < end; ++i) again[i] = worker;
      });
      EXPECT_EQ(again, worker_of);
    }
  }
}

TEST(ThreadPool, ShareRunsEveryItemOnceAndMixesWithParallelFor) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (int round = 0; round < 50; ++round) {
      for (int n : {0, 1, 2, 7, 100}) {
        std::vector<std::atomic<int>> visits(n);
        pool.share(n, [&](int i) { ++visits[i]; });
        for (int i = 0; i < n; ++i) ASSERT_EQ(visits[i].load(), 1) << "n " << n << " item " << i;
        std::vector<int> slices(n, 0);
        pool.parallel_for(n, [&](int begin, int end, int) {
          for (int i = begin; i < end; ++i) ++slices[i];
        });
        for (int i = 0; i < n; ++i) ASSERT_EQ(slices[i], 1);
      }
    }
  }
}

// While one thread holds an item, the other takes every other item: nothing is assigned to a
// thread in advance (with parallel_for's fixed halves the held item's thread would own half of
// them and this would wait out the 20 s).
TEST(ThreadPool, ShareHandsTheRestToTheFreeThreadWhileOneIsHeld) {
  ThreadPool pool(2);
  constexpr int kItems = 16;
  std::atomic<int> done{0};
  std::atomic<bool> released_in_time{false};
  pool.share(kItems, [&](int i) {
    if (i == 0) {  // held until every other item is done
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (done.load() < kItems - 1 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      released_in_time = done.load() == kItems - 1;
    }
    ++done;
  });
  EXPECT_EQ(done.load(), kItems);
  EXPECT_TRUE(released_in_time.load());
}

}  // namespace
}  // namespace sinav
