// Live progress of training runs read from their progress.csv files, for the status line that
// `sinav reproduce` and a local `sinav sweep` show while their runs train (in threads or child
// processes that write nothing to the terminal themselves). Torch-free.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

namespace sinav {

class RunWatch {
 public:
  void add(const std::string& label, const std::string& run_dir, int64_t total_steps);
  void remove(const std::string& label);
  bool empty() const { return runs_.empty(); }
  // "si_seed0 1.21M/2.00M 8.1k/s ETA 1m38s success 0.93 | sa_k0_seed0 ..." (the rate from the
  // previous call's reading; a run with no update yet shows "starting").
  std::string line();

 private:
  struct Run {
    std::string dir;
    int64_t total = 0;
    double last_step = -1.0;
    std::chrono::steady_clock::time_point last_time;
    double rate = 0.0;  // steps/s
  };
  std::map<std::string, Run> runs_;
};

// "1.21M", "512k", "900": a step count in three digits.
std::string short_count(double n);
// "1h02m", "3m12s", "42s".
std::string short_duration(double seconds);

}  // namespace sinav
