#include "sinav/base/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "sinav/base/signals_held.h"

namespace sinav {
namespace {

// How long a thread spins for the next call (a worker) or the last item (the caller) before it
// sleeps on a condition variable. A training loop's rounds follow each other within tens of
// microseconds, and waking a sleeping thread costs about as much (a futex and the scheduler;
// more in a virtual machine), which made sharing a minibatch slower than running it alone.
constexpr auto kSpin = std::chrono::microseconds(200);

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until done() or kSpin has passed; returns done().
template <typename Done>
bool spin_for(const Done& done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpu_relax();
    }
    if (std::chrono::steady_clock::now() >= until) return done();
  }
}

}  // namespace

ThreadPool::ThreadPool(int num_threads) {
  if (num_threads < 1) throw std::invalid_argument("threads must be >= 1");
  for (int w = 1; w < num_threads; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true);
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
    pending_.store(static_cast<int>(workers_.size()));
    generation_.fetch_add(1);
  }
  start_cv_.notify_all();
  run_slice(0);
  spin_for([this] { return pending_.load() == 0; });
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_.load() == 0; });
  task_ = nullptr;
}

bool ShareSite::in_probe() const {
  return calls_ >= next_probe_ && calls_ < next_probe_ + kProbeCalls;
}

bool ShareSite::solo_next() const {
  if (mean_s_[0] < 0.0) return false;  // shared until it is timed, then solo until it is
  if (mean_s_[1] < 0.0) return true;
  return in_probe() ? probe_solo_ : mean_s_[1] < mean_s_[0];
}

void ShareSite::record(bool solo, double seconds) {
  // The first call after a switch is not timed: a shared one wakes workers that slept through
  // the solo calls (tens of µs), which the calls after it do not pay.
  const bool timed = calls_ > 0 && solo == last_solo_;
  last_solo_ = solo;
  if (timed && in_probe()) {
    probe_s_ += seconds;
    ++probe_timed_;
  } else if (timed) {
    double& mean = mean_s_[solo ? 1 : 0];
    mean = mean < 0.0 ? seconds : 0.8 * mean + 0.2 * seconds;
  }
  const bool probe_ends = calls_ == next_probe_ + kProbeCalls - 1;
  if (probe_ends && probe_timed_ > 0) {
    // The probe's mean replaces the old one of its way, which may date from a machine busier (or
    // idler) than now.
    mean_s_[probe_solo_ ? 1 : 0] = probe_s_ / probe_timed_;
    probe_s_ = 0.0;
    probe_timed_ = 0;
  }
  const bool known = mean_s_[0] >= 0.0 && mean_s_[1] >= 0.0;
  if (probe_ends) {
    const bool still_slower = known && (mean_s_[1] < mean_s_[0]) != probe_solo_;
    probe_every_ = still_slower ? std::min(2 * probe_every_, kLastProbe) : kFirstProbe;
    next_probe_ = calls_ + 1 + probe_every_;
  }
  ++calls_;
  if (calls_ == next_probe_) probe_solo_ = known && !(mean_s_[1] < mean_s_[0]);  // the other way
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
    items_next_ = 0;
    items_done_.store(0);
    generation_.fetch_add(1);
  }
  start_cv_.notify_all();
  take_items();
  spin_for([this, n] { return items_done_.load() == n; });
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return items_done_.load() == items_n_; });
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
    if (items_done_.fetch_add(1) + 1 == items_n_) done_cv_.notify_one();
  }
}

void ThreadPool::worker_loop(int worker) {
  // A worker never takes an asynchronous signal: they go to threads that handle them, and the
  // products it runs need none (base/signals_held.h).
  const SignalsHeld held;
  uint64_t seen = 0;
  for (;;) {
    bool slice = false;
    auto woken = [&] { return stopping_.load() || generation_.load() != seen; };
    spin_for(woken);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, woken);
      if (stopping_.load()) return;
      seen = generation_.load();
      slice = task_ != nullptr;
    }
    if (!slice) {
      take_items();
      continue;
    }
    run_slice(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_.fetch_sub(1) == 1) done_cv_.notify_one();
    }
  }
}

}  // namespace sinav
