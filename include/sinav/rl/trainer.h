// The training loop: rollouts from a VecEnv with batched policy inference, PPO updates by the
// learner of train.backend (learner.h), checkpoints with the complete state (checkpoint.h), and
// the run directory of `sinav train`. Torch-free.
#pragma once

#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sinav/config/experiment_config.h"
#include "sinav/rl/progress.h"

namespace sinav::rl {

// Time spent in one iteration (rollout + update), wall clock.
struct IterationTiming {
  double inference_s = 0;  // policy forward passes during the rollout
  double env_s = 0;        // VecEnv::step
  double rollout_s = 0;    // whole rollout (inference + env + bookkeeping + GAE)
  double update_s = 0;     // PPO update
};

class Trainer {
 public:
  // Builds the envs, the model (torch seeded with config.train.seed) and the optimizer.
  // Throws std::invalid_argument on an inconsistent config.
  explicit Trainer(const ExperimentConfig& config);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  // One rollout of ppo.n_steps env steps and one PPO update. Throws TrainingDiverged when a loss
  // or parameter became NaN/inf (the model is then unusable; the caller keeps the last
  // checkpoint).
  ProgressRow iterate();
  const IterationTiming& last_timing() const;

  int64_t steps() const;
  int updates() const;
  const ExperimentConfig& config() const;

  // Checkpoint: learner (parameters, Adam), RNG, counters, episode window and every env's state.
  // save is atomic; load throws std::runtime_error naming the file if it is missing, damaged, or
  // from another configuration.
  void save_checkpoint(const std::string& path) const;
  void load_checkpoint(const std::string& path);
  // The TorchScript policy (see policy_runner.h), written atomically.
  void export_model(const std::string& path) const;

  // Every parameter in nn's flat layout (tests compare them bit for bit).
  std::vector<float> flat_parameters() const;
  // Deterministic action means for observations (batch, max_humans, row_size) and masks.
  std::vector<float> act_deterministic(const std::vector<float>& obs,
                                       const std::vector<float>& mask, int batch) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrainOptions {
  std::string out_dir;
  bool resume = false;        // continue from the last checkpoint in out_dir/checkpoints
  bool force = false;         // overwrite a previous run in out_dir
  bool progress_bar = false;  // a redrawn terminal line instead of plain log lines
  bool quiet = false;         // no line per update or per 10 s (only what goes wrong)
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT): checkpoint after this update
  // Test hook: return after this many updates of this process without writing anything more
  // (a SIGKILL at an update boundary). < 0: off.
  int stop_after_updates = -1;
  std::ostream* log = nullptr;  // default std::cerr
};

struct TrainOutcome {
  int64_t steps = 0;
  int updates = 0;
  double wall_seconds = 0;
  bool interrupted = false;  // stopped by options.stop
  bool killed = false;       // stopped by stop_after_updates
  ProgressRow last;
  std::string model_path;
};

// Options for a run directory that a job may find in any state (a sweep cell, a reproduce run):
// continue from its newest checkpoint, or start afresh (replacing a run killed before its first
// checkpoint).
TrainOptions continue_or_start(const std::string& out_dir);

// `sinav train`: out_dir/{config.yaml, progress.csv, checkpoints/, model.pt, summary.json}.
// Throws std::runtime_error for an out_dir holding another run (without resume/force), a missing
// checkpoint on resume, or a config that differs from the checkpoint's.
TrainOutcome run_training(const ExperimentConfig& config, const TrainOptions& options);

// The checkpoint files in dir (ckpt_<step>.bin), newest first, and the newest one ("" if none).
std::vector<std::string> checkpoints_newest_first(const std::string& checkpoint_dir);
std::string latest_checkpoint(const std::string& checkpoint_dir);

}  // namespace sinav::rl
