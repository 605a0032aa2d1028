// Rollout storage for PPO: one update's worth of transitions in contiguous float arrays,
// (steps, envs, ...) row-major, written in place by the trainer and read by PPO::update.
#pragma once

#include <cstdint>
#include <vector>

namespace sinav::rl {

struct RolloutBuffer {
  int steps = 0;  // per env
  int envs = 0;
  int rows = 0;      // max_humans
  int row_size = 0;  // values per row
  static constexpr int kActionSize = 2;

  std::vector<float> obs;         // (steps, envs, rows, row_size)
  std::vector<float> mask;        // (steps, envs, rows)
  std::vector<float> actions;     // (steps, envs, 2), unclipped Gaussian samples
  std::vector<float> log_probs;   // (steps, envs)
  std::vector<float> values;      // (steps, envs)
  std::vector<float> rewards;     // (steps, envs)
  std::vector<uint8_t> dones;     // (steps, envs)
  std::vector<float> advantages;  // (steps, envs), after compute_advantages
  std::vector<float> returns;     // (steps, envs)
  std::vector<float> targets;     // (steps, envs, rows): each row's hidden r_prox, only for the
                                  // aux head (ppo.aux_r_prox), else empty

  void resize(int steps_, int envs_, int rows_, int row_size_, bool with_targets = false) {
    steps = steps_, envs = envs_, rows = rows_, row_size = row_size_;
    const size_t n = static_cast<size_t>(steps) * envs;
    obs.assign(n * rows * row_size, 0.0f);
    mask.assign(n * rows, 0.0f);
    actions.assign(n * kActionSize, 0.0f);
    log_probs.assign(n, 0.0f);
    values.assign(n, 0.0f);
    rewards.assign(n, 0.0f);
    dones.assign(n, 0);
    advantages.assign(n, 0.0f);
    returns.assign(n, 0.0f);
    targets.assign(with_targets ? n * rows : 0, 0.0f);
  }
  int size() const { return steps * envs; }
  int obs_size() const { return rows * row_size; }
  // True when every row of every stored observation is a real human (mask all ones): the policy
  // may then use the fused LSTM.
  bool all_rows_real() const {
    for (float m : mask) {
      if (m < 0.5f) return false;
    }
    return true;
  }
};

}  // namespace sinav::rl
