// N environments stepped together into contiguous buffers (EnvPool / PufferLib style). Env i uses
// seed stream vec_env_seed(seed, i): its e-th episode is drawn from mix_seed(vec_env_seed(seed, i),
// e). Envs that end an
// episode reset in the same step; their final observation and info are kept. Results are
// identical for any thread count (each env writes only its own rows).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sinav/base/thread_pool.h"
#include "sinav/env/env.h"

namespace sinav {

// The seed stream of env `index` of a vector env seeded `seed`: `seed` itself for env 0 (a
// one-env run draws what a single env does), a SplitMix64 hash of (seed, index) for the others,
// so nearby seeds share no env streams (with `seed + index`, seeds s and s + 1 shared 15 of 16)
// and no seed wraps around onto another's.
uint64_t vec_env_seed(uint64_t seed, int index);

class VecEnv {
 public:
  // A step fans out to the pool only when the envs hold at least this many agents in all (rows
  // counted): below, the hand-off costs more than it saves (measured: 16 envs of 8 agents take
  // 6 ms per 128 steps inline, 13 ms on 2 threads).
  static constexpr int64_t kParallelAgents = 512;

  VecEnv(const EnvConfig& config, int num_envs, uint64_t seed, int threads = 1);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int obs_size() const { return envs_[0].obs_size(); }
  int max_humans() const { return envs_[0].max_humans(); }
  int row_size() const { return envs_[0].row_size(); }

  // Resets every env to its first episode.
  void reset();
  // actions: (num_envs x 2) floats in [-1, 1].
  void step(const float* actions);

  // Buffers, valid until the next step/reset.
  float* observations() { return obs_.data(); }             // (num_envs, max_humans, row_size)
  float* masks() { return mask_.data(); }                   // (num_envs, max_humans)
  float* rewards() { return reward_.data(); }               // (num_envs)
  uint8_t* terminated() { return terminated_.data(); }      // (num_envs)
  uint8_t* truncated() { return truncated_.data(); }        // (num_envs)
  // Where terminated|truncated: the observation the episode ended with (the live buffers already
  // hold the next episode's first observation).
  float* final_observations() { return final_obs_.data(); } // (num_envs, max_humans, row_size)
  float* final_masks() { return final_mask_.data(); }       // (num_envs, max_humans)
  // The info of the step just taken (for a finished env: of its final step).
  const StepInfo& info(int env) const { return infos_[env]; }
  const Env& env(int i) const { return envs_[i]; }
  // Every env's robot reward weights (Env::set_training_reward).
  void set_training_reward(const RewardWeights& weights);
  // Every env's Env::set_training_human_robot_space.
  void set_training_human_robot_space(double share);

  // Every env's state, the seeds' episode counters and the buffers, as one binary blob, so a
  // training run resumes exactly where it stopped. load_state throws std::runtime_error on a
  // blob from another configuration or number of envs, or on corrupt data.
  std::string save_state() const;
  void load_state(const std::string& state);

 private:
  void reset_env(int i);

  std::vector<Env> envs_;
  std::vector<uint64_t> seeds_;       // (num_envs), vec_env_seed(seed, i)
  std::vector<uint64_t> episodes_;    // (num_envs), episodes started
  std::vector<float> obs_, mask_, final_obs_, final_mask_, reward_;
  std::vector<uint8_t> terminated_, truncated_;
  std::vector<StepInfo> infos_;
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace sinav
