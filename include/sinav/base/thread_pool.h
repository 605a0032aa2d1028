// A small fixed pool of worker threads for data-parallel loops. The calling thread takes part, so
// a pool of 1 thread runs everything inline. Work is split into contiguous index ranges whose
// results are written to disjoint slots, so outcomes never depend on the thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sinav {

// One call site of ThreadPool::share() that runs again and again (a training loop's), or a
// group of calls that its owner times as one (a PPO minibatch: nn::PpoUpdate): it times its
// calls both ways and runs them on the calling thread alone while that has lately been the
// faster way, as it is when other processes keep the workers off their cores. The other way is
// tried again now and then for a few calls (its first one untimed: it wakes the workers), whose
// mean replaces that way's old one, and less often each time it is still slower. A probe is long
// enough to meet the stalls of a busy machine (a shared call whose worker is preempted holding
// an item takes several times the others). Which way a call went never changes its results: the
// items and what they write are the same.
class ShareSite {
 public:
  bool solo_next() const;  // how the next call runs
  void record(bool solo, double seconds);

 private:
  bool in_probe() const;
  static constexpr int64_t kFirstProbe = 16, kLastProbe = 1024;  // calls between probes
  static constexpr int64_t kProbeCalls = 8;                      // a probe's calls the other way
  double mean_s_[2] = {-1.0, -1.0};  // per call, shared [0] and solo [1]; -1: not yet timed
  double probe_s_ = 0.0;             // the running probe's timed calls: their seconds, count
  int64_t probe_timed_ = 0;
  int64_t next_probe_ = kFirstProbe, probe_every_ = kFirstProbe, calls_ = 0;
  bool last_solo_ = false;   // how the last call ran
  bool probe_solo_ = false;  // how the probe's calls run
};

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

  // Calls fn(item) once for every item of [0, n), each taken by whichever thread is free next:
  // the calling thread and the workers that wake in time. Returns when every item is done; it
  // never waits for a worker that has not taken one, so a worker kept off its core by another
  // process delays nothing but the item it holds. fn must give the same result on any thread
  // (write per item, not per thread). With a site, the calls may run on the calling thread alone
  // (ShareSite). Not reentrant.
  void share(int n, const std::function<void(int)>& fn, ShareSite* site = nullptr);

 private:
  void worker_loop(int worker);
  void run_slice(int worker);
  void share_items(int n, const std::function<void(int)>& fn);
  void take_items();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(int, int, int)>* task_ = nullptr;
  int task_n_ = 0;
  // share()'s items: the next one to take and how many are done (written under mutex_; the
  // atomics are also read without it by the threads that spin before they sleep).
  const std::function<void(int)>* items_ = nullptr;
  int items_n_ = 0, items_next_ = 0;
  std::atomic<int> items_done_{0};
  std::atomic<uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace sinav
