// A small fixed pool of worker threads for data-parallel loops. The calling thread takes part, so
// a pool of 1 thread runs everything inline. Work is split into contiguous index ranges whose
// results are written to disjoint slots, so outcomes never depend on the thread count.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sinav {

class ThreadPool {
 public:
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int num_threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(begin, end, worker) on num_threads() contiguous slices of [0, n); worker is in
  // [0, num_threads()). Returns when every slice is done. Not reentrant.
  void parallel_for(int n, const std::function<void(int, int, int)>& fn);

 private:
  void worker_loop(int worker);
  void run_slice(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(int, int, int)>* task_ = nullptr;
  int task_n_ = 0;
  uint64_t generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
};

}  // namespace sinav
