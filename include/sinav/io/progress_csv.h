// Reading a training run's progress.csv (written by src/rl/progress.cc: one row per PPO update,
// columns named in the header) for the reports of `sinav reproduce` and `sinav sweep` and for the
// convergence check of a resumed run.
#pragma once

#include <string>
#include <vector>

namespace sinav {

// The columns a report or a resumed run reads back, each with its header name.
#define SINAV_PROGRESS_COLUMNS(X) \
  X(step)           /* env steps at the end of each update */ \
  X(episodes)       /* episodes finished so far */ \
  X(success_rate)   /* over the last 100 episodes, as the rates and means below */ \
  X(collision_rate) \
  X(timeout_rate)   \
  X(ep_return_mean) \
  X(ep_length_mean)

struct ProgressColumns {
#define SINAV_COLUMN(name) std::vector<double> name;
  SINAV_PROGRESS_COLUMNS(SINAV_COLUMN)
#undef SINAV_COLUMN
  size_t rows() const { return step.size(); }
};

// Those columns; all empty when the file is missing or has no step and success_rate columns (a
// column missing from the header stays empty).
// Throws std::invalid_argument naming the file and line for a row that is not numbers.
ProgressColumns read_progress_csv(const std::string& path);

// The first step at which success_rate has been >= `threshold` for `updates` updates in a row
// (the step of the last of them), or -1.
double converged_step(const ProgressColumns& progress, double threshold, int updates);

}  // namespace sinav
