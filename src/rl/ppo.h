// PPO's update (Schulman et al. 2017) in the form of Stable-Baselines3 (docs/ppo.md lists where
// it matches and where it differs). Private to src/rl (includes libtorch).
#pragma once

#include <torch/torch.h>

#include <functional>
#include <memory>
#include <vector>

#include "nn/ppo_update.h"
#include "rl/policy.h"
#include "sinav/base/rng.h"
#include "sinav/config/experiment_config.h"

namespace sinav::rl {

using UpdateStats = nn::UpdateStats;

struct LossTerms {
  torch::Tensor policy_loss, value_loss, entropy_loss, loss, approx_kl, clip_fraction;
};

// The loss on one minibatch (SB3's formulas). advantages are normalised here when
// normalize_advantage is set (mean 0, unbiased std 1, eps 1e-8).
LossTerms ppo_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                   const torch::Tensor& advantages, const torch::Tensor& values,
                   const torch::Tensor& returns, const torch::Tensor& entropy,
                   const PpoConfig& config);

// The rollout as tensors (views, no copies), what one PPO update reads.
struct RolloutTensors {
  torch::Tensor obs, mask, actions, old_log_prob, advantages, returns;
  bool all_real = true;  // every row a human (no padding): the LSTM needs no mask
};

class Ppo {
 public:
  // threads: each minibatch's forward/backward is split over this many threads (one torch
  // thread each); the result depends on the count (summation order), not on timing.
  Ppo(ActorCritic model, const PpoConfig& config, int threads = 1);

  // Called after backward and before clipping and the optimizer step with every parameter
  // (their .grad() filled): the place to all-reduce gradients across processes.
  using GradientHook = std::function<void(std::vector<torch::Tensor>& params)>;
  void set_gradient_hook(GradientHook hook) { hook_ = std::move(hook); }

  // n_epochs passes over the buffer in minibatches drawn with `rng` (Fisher-Yates).
  UpdateStats update(const nn::RolloutView& rollout, Rng& rng);

  torch::optim::Adam& optimizer() { return *optimizer_; }
  const torch::optim::Adam& optimizer() const { return *optimizer_; }
  const PpoConfig& config() const { return config_; }

 private:
  ActorCritic model_;
  PpoConfig config_;
  PpoConfig no_norm_config_;  // advantages are normalised once per minibatch, before the split
  // One minibatch (`index` into the rollout): the loss split over the threads, the gradients
  // summed in a fixed order, clipped and applied. Returns the minibatch's (policy, value,
  // entropy, kl, clip) and adds its gradient norm to *grad_norm_sum.
  torch::Tensor minibatch_step(const RolloutTensors& r, const torch::Tensor& index,
                               double* grad_norm_sum);

  int threads_ = 1;
  std::vector<torch::Tensor> params_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  GradientHook hook_;
};

}  // namespace sinav::rl
