// Training progress: the episode statistics window, DIR/progress.csv and the terminal line.
// Torch-free.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sinav/env/episode.h"

namespace sinav::rl {

// One row of progress.csv, written after every update.
struct ProgressRow {
  int64_t step = 0;                                               // env steps so far
  int64_t episodes = 0;                                           // episodes finished so far
  double success_rate = 0, collision_rate = 0, timeout_rate = 0;  // over the window (below)
  double ep_return_mean = 0, ep_length_mean = 0;                  // over the window
  double fps = 0;  // env steps per second of this update (rollout + learning)
  double policy_loss = 0, value_loss = 0, entropy = 0, approx_kl = 0, clip_fraction = 0,
         explained_variance = 0;
  // Not in the CSV:
  int update = 0;
  double aux_loss = 0;  // the aux head's mean squared error (ppo.aux_r_prox), 0 without it
  double rollout_seconds = 0, update_seconds = 0;
};

extern const char* const kProgressColumns;  // the CSV header line (no newline)
std::string format_progress_row(const ProgressRow& row);

// The last `capacity` finished episodes (Stable-Baselines3's ep_info_buffer: 100), so the rates
// are smooth and comparable with SB3's rollout/ep_rew_mean.
class EpisodeWindow {
 public:
  struct Episode {
    EpisodeEnd end;
    float ep_return;
    int length;
  };
  explicit EpisodeWindow(size_t capacity = 100) : capacity_(capacity) {}
  void add(const Episode& e);
  void fill(ProgressRow* row) const;  // rates and means (0 while empty)
  const std::deque<Episode>& episodes() const { return episodes_; }
  void clear() { episodes_.clear(); }

 private:
  size_t capacity_;
  std::deque<Episode> episodes_;
};

// Keeps the header and the rows with step <= max_step (after a resume). Missing file: creates it
// with the header. Atomic.
void truncate_progress_csv(const std::string& path, int64_t max_step);
void append_line(const std::string& path, const std::string& line);

// "[#####.....] 40.0%  800k/2.00M steps  6.1k steps/s  success 0.93  ETA 3m12s"
std::string progress_bar_line(const ProgressRow& row, int64_t total_steps, double elapsed_s,
                              int64_t start_step);

}  // namespace sinav::rl
