// The thread pool (src/sim/thread_pool.cc): every index is visited exactly once, in contiguous
// slices that depend only on the thread count, and the pool is reusable.
#include "sinav/base/thread_pool.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sinav
