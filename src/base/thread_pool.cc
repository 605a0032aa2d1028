#include "sinav/base/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "sinav/base/signals_held.h"

namespace sinav {

ThreadPool::ThreadPool(int num_threads) {
  if (num_threads < 1) throw std::invalid_argument("threads must be >= 1");
  for (int w = 1; w < num_threads; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run_slice(int worker) {
  const int threads = num_threads();
  const int begin = static_cast<int>(static_cast<int64_t>(task_n_) * worker / threads);
  const int end = static_cast<int>(static_cast<int64_t>(task_n_) * (worker + 1) / threads);
  if (begin < end) (*task_)(begin, end, worker);
}

void ThreadPool::parallel_for(int n, const std::function<void(int, int, int)>& fn) {
  if (workers_.empty() || n <= 1) {
    if (n > 0) fn(0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &fn;
    task_n_ = n;
    items_ = nullptr;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_cv_.notify_all();
  run_slice(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
  task_ = nullptr;
}

bool ShareSite::solo_next() const {
  const bool unknown = mean_s_[0] < 0.0 || mean_s_[1] < 0.0;
  if (unknown) return mean_s_[0] >= 0.0;  // shared first, then solo once
  const bool faster_solo = mean_s_[1] < mean_s_[0];
  return calls_ == next_probe_ ? !faster_solo : faster_solo;
}

void ShareSite::record(bool solo, double seconds) {
  const bool probe = calls_ == next_probe_;
  const bool was_solo_faster = mean_s_[1] >= 0.0 && mean_s_[1] < mean_s_[0];
  double& mean = mean_s_[solo ? 1 : 0];
  mean = mean < 0.0 ? seconds : 0.8 * mean + 0.2 * seconds;
  if (probe) {
    const bool still_slower = (mean_s_[1] < mean_s_[0]) == was_solo_faster;
    probe_every_ = still_slower ? std::min(2 * probe_every_, kLastProbe) : kFirstProbe;
    next_probe_ = calls_ + probe_every_;
  }
  ++calls_;
}

void ThreadPool::share(int n, const std::function<void(int)>& fn, ShareSite* site) {
  if (workers_.empty() || n <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  const bool solo = site != nullptr && site->solo_next();
  const auto t0 = std::chrono::steady_clock::now();
  if (solo) {
    for (int i = 0; i < n; ++i) fn(i);
  } else {
    share_items(n, fn);
  }
  if (site != nullptr) {
    site->record(solo,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

void ThreadPool::share_items(int n, const std::function<void(int)>& fn) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = nullptr;
    items_ = &fn;
    items_n_ = n;
    items_next_ = items_done_ = 0;
    ++generation_;
  }
  start_cv_.notify_all();
  take_items();
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return items_done_ == items_n_; });
  items_ = nullptr;  // a worker waking later finds nothing to take
}

void ThreadPool::take_items() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (items_ != nullptr && items_next_ < items_n_) {
    const int item = items_next_++;
    const std::function<void(int)>* fn = items_;
    lock.unlock();
    (*fn)(item);
    lock.lock();
    if (++items_done_ == items_n_) done_cv_.notify_one();
  }
}

void ThreadPool::worker_loop(int worker) {
  // A worker never takes an asynchronous signal: they go to threads that handle them, and the
  // products it runs need none (base/signals_held.h).
  const SignalsHeld held;
  uint64_t seen = 0;
  for (;;) {
    bool slice = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      slice = task_ != nullptr;
    }
    if (!slice) {
      take_items();
      continue;
    }
    run_slice(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

}  // namespace sinav
