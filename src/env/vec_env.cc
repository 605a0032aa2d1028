#include "sinav/env/vec_env.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sinav/base/rng.h"

namespace sinav {

uint64_t vec_env_seed(uint64_t seed, int index) {
  if (index == 0) return seed;
  // A stream id of its own (top bit set) keeps these apart from the episodes' mix_seed(seed, e).
  return mix_seed(seed, (uint64_t{1} << 63) | static_cast<uint64_t>(index));
}

VecEnv::VecEnv(const EnvConfig& config, int num_envs, uint64_t seed, int threads) {
  if (num_envs < 1) throw std::invalid_argument("num_envs must be >= 1");
  if (threads < 1) throw std::invalid_argument("threads must be >= 1");
  envs_.reserve(num_envs);
  for (int i = 0; i < num_envs; ++i) {
    envs_.emplace_back(config);
    seeds_.push_back(vec_env_seed(seed, i));
  }
  episodes_.assign(num_envs, 0);
  const size_t obs = static_cast<size_t>(num_envs) * obs_size();
  const size_t rows = static_cast<size_t>(num_envs) * max_humans();
  obs_.assign(obs, 0.0f);
  final_obs_.assign(obs, 0.0f);
  mask_.assign(rows, 0.0f);
  final_mask_.assign(rows, 0.0f);
  reward_.assign(num_envs, 0.0f);
  terminated_.assign(num_envs, 0);
  truncated_.assign(num_envs, 0);
  infos_.resize(num_envs);
  pool_ = std::make_unique<ThreadPool>(std::min(threads, num_envs));
}

void VecEnv::reset_env(int i) {
  const uint64_t episode_seed = mix_seed(seeds_[i], episodes_[i]++);
  envs_[i].reset(episode_seed, &obs_[static_cast<size_t>(i) * obs_size()],
                 &mask_[static_cast<size_t>(i) * max_humans()]);
}

void VecEnv::set_training_reward(const RewardWeights& weights) {
  for (Env& e : envs_) e.set_training_reward(weights);
}

void VecEnv::set_training_human_robot_space(double share) {
  for (Env& e : envs_) e.set_training_human_robot_space(share);
}

void VecEnv::reset() {
  pool_->parallel_for(num_envs(), [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      episodes_[i] = 0;
      reset_env(i);
      infos_[i] = envs_[i].info();
      reward_[i] = 0.0f;
      terminated_[i] = truncated_[i] = 0;
    }
  });
}

void VecEnv::step(const float* actions) {
  // Reject bad actions here, on the caller's thread, before any env moves.
  if (envs_[0].config().invalid_action == InvalidActionPolicy::kReject) {
    for (int k = 0; k < 2 * num_envs(); ++k) {
      if (!std::isfinite(actions[k])) {
        throw std::invalid_argument("action of env " + std::to_string(k / 2) + " component " +
                                    std::to_string(k % 2) + " is not finite");
      }
    }
  }
  const int obs = obs_size(), rows = max_humans();
  // Small steps (a few microseconds in all) are faster on this thread than handed to the pool.
  const bool fan_out = static_cast<int64_t>(num_envs()) * (max_humans() + 1) >= kParallelAgents;
  auto step_envs = [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      float* o = &obs_[static_cast<size_t>(i) * obs];
      float* m = &mask_[static_cast<size_t>(i) * rows];
      const StepResult r = envs_[i].step(actions + 2 * i, o, m);
      reward_[i] = static_cast<float>(r.reward);
      terminated_[i] = r.terminated;
      truncated_[i] = r.truncated;
      infos_[i] = envs_[i].info();
      if (r.terminated || r.truncated) {
        std::memcpy(&final_obs_[static_cast<size_t>(i) * obs], o, sizeof(float) * obs);
        std::memcpy(&final_mask_[static_cast<size_t>(i) * rows], m, sizeof(float) * rows);
        reset_env(i);  // auto-reset in the same step
      }
    }
  };
  if (fan_out) {
    pool_->parallel_for(num_envs(), step_envs);
  } else {
    step_envs(0, num_envs(), 0);
  }
}

}  // namespace sinav
