// The thread pool (src/base/thread_pool.cc): every index is visited exactly once, in contiguous
// slices that depend only on the thread count, and the pool is reusable; share() hands out its
// items one at a time to whichever thread is free.
#include "sinav/base/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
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

// ShareSite on made-up timings. `times(solo)` gives a call's seconds; returns how the calls ran.
std::vector<bool> drive(ShareSite* site, int calls, const std::function<double(bool, int)>& times) {
  std::vector<bool> ran;
  for (int i = 0; i < calls; ++i) {
    const bool solo = site->solo_next();
    site->record(solo, times(solo, i));
    ran.push_back(solo);
  }
  return ran;
}

int solo_calls(const std::vector<bool>& ran, size_t from, size_t to) {
  int n = 0;
  for (size_t i = from; i < to; ++i) n += ran[i] ? 1 : 0;
  return n;
}

// The first shared call after solo ones wakes sleeping workers and is slow; it must not decide.
TEST(ShareSite, SharesWhenSharedIsFasterThoughItsFirstCallIsSlow) {
  ShareSite site;
  bool last_solo = true;
  const std::vector<bool> ran = drive(&site, 400, [&](bool solo, int) {
    const double t = solo ? 1.0e-3 : (last_solo ? 5.0e-3 : 0.6e-3);  // a wake-up, then fast
    last_solo = solo;
    return t;
  });
  EXPECT_LE(solo_calls(ran, 100, 400), 3 * 300 / 16) << "only probes may run solo";
  EXPECT_FALSE(ran.back());
}

TEST(ShareSite, RunsSoloWhenThatIsFasterAndProbesLessAndLessOften) {
  ShareSite site;
  const std::vector<bool> ran =
      drive(&site, 5000, [](bool solo, int) { return solo ? 1.0e-3 : 2.0e-3; });
  const int shared_late = 5000 - 2000 - solo_calls(ran, 2000, 5000);
  EXPECT_GT(shared_late, 0) << "it must still probe";
  EXPECT_LE(shared_late, 3 * 8) << "probes of 8 calls at most every 1024 calls by then";
  EXPECT_TRUE(ran.back());
}

// A busy machine: most shared calls are faster than solo ones, but one in four stalls (its
// worker preempted holding an item), which makes sharing slower on the whole. A probe must see
// the stalls, not two lucky calls, and then back off.
TEST(ShareSite, StaysSoloWhenRareStallsMakeSharingSlowerOnTheWhole) {
  ShareSite site;
  bool last_solo = true;
  int shared_calls = 0;
  const std::vector<bool> ran = drive(&site, 5000, [&](bool solo, int) {
    double t = 1.0e-3;
    if (!solo) t = last_solo ? 5.0e-3 : (++shared_calls % 4 == 0 ? 4.0e-3 : 0.6e-3);
    last_solo = solo;
    return t;  // shared: 1.45 ms a call on average, solo 1 ms
  });
  const int shared_late = 3000 - solo_calls(ran, 2000, 5000);
  EXPECT_LE(shared_late, 3 * 8) << "probes of 8 calls at most every 1024 calls by then";
}

// Sharing was slower while another job held the second core; once it is free, a probe's fresh
// timing (not an average with the old one) brings the site back to sharing.
TEST(ShareSite, ComesBackToSharingWhenTheMachineQuietens) {
  ShareSite site;
  bool last_solo = true;
  const std::vector<bool> ran = drive(&site, 6000, [&](bool solo, int i) {
    const bool busy = i < 3000;
    const double shared = last_solo ? 5.0e-3 : (busy ? 3.0e-3 : 0.6e-3);
    last_solo = solo;
    return solo ? 1.0e-3 : shared;
  });
  EXPECT_GE(solo_calls(ran, 1000, 3000), 1900) << "solo while the core is busy";
  EXPECT_LE(solo_calls(ran, 4200, 6000), 3 * 1800 / 16) << "shared again within a probe period";
}

}  // namespace
}  // namespace sinav
