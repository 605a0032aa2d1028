// Reading a training run's progress.csv (written by src/rl/progress.cc: one row per PPO update,
// columns named in the header) for the reports of `sinav reproduce` and `sinav sweep` and for the
// convergence check of a resumed run.
#pragma once

#include <string>
#include <vector>

namespace sinav {

struct ProgressColumns {
  std::vector<double> step;          // env steps at the end of each update
  std::vector<double> success_rate;  // over the last 100 episodes
};

// The step and success_rate columns; empty when the file is missing or has no such columns.
// Throws std::invalid_argument naming the file and line for a row that is not numbers.
ProgressColumns read_progress_csv(const std::string& path);

// The first step at which success_rate has been >= `threshold` for `updates` updates in a row
// (the step of the last of them), or -1.
double converged_step(const ProgressColumns& progress, double threshold, int updates);

}  // namespace sinav
