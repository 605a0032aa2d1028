// PPO's update (Schulman et al. 2017) in the form of Stable-Baselines3 (docs/ppo.md lists where
// it matches and where it differs). Private to src/rl (includes libtorch).
#pragma once

#include <torch/torch.h>

#include <functional>
#include <memory>
#include <vector>

#include "rl/policy.h"
#include "rl/rollout.h"
#include "sinav/experiment_config.h"
#include "sinav/rng.h"

namespace sinav::rl {

struct UpdateStats {
  double policy_loss = 0.0;         // mean over minibatches of the clipped surrogate loss
  double value_loss = 0.0;          // mean squared error of the value head
  double entropy = 0.0;             // mean policy entropy (nats)
  double approx_kl = 0.0;           // mean of (ratio - 1) - log ratio
  double clip_fraction = 0.0;       // fraction of samples with |ratio - 1| > clip
  double explained_variance = 0.0;  // of the rollout's values for its returns
  double grad_norm = 0.0;           // mean pre-clip gradient norm
  bool finite = true;               // false if a loss or gradient was NaN/inf
};

struct LossTerms {
  torch::Tensor policy_loss, value_loss, entropy_loss, loss, approx_kl, clip_fraction;
};

// The loss on one minibatch (SB3's formulas). advantages are normalised here when
// normalize_advantage is set (mean 0, unbiased std 1, eps 1e-8).
LossTerms ppo_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                   const torch::Tensor& advantages, const torch::Tensor& values,
                   const torch::Tensor& returns, const torch::Tensor& entropy,
                   const PpoConfig& config);

// 1 - Var(returns - values) / Var(returns); NaN when Var(returns) = 0 (as SB3).
double explained_variance(const std::vector<float>& values, const std::vector<float>& returns);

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
  UpdateStats update(const RolloutBuffer& buffer, Rng& rng);

  torch::optim::Adam& optimizer() { return *optimizer_; }
  const PpoConfig& config() const { return config_; }

 private:
  ActorCritic model_;
  PpoConfig config_;
  PpoConfig no_norm_config_;  // advantages are normalised once per minibatch, before the split
  int threads_ = 1;
  std::vector<torch::Tensor> params_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  GradientHook hook_;
};

}  // namespace sinav::rl
