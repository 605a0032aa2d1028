// The policy and its PPO update behind one interface, with two back ends (train.backend):
// `fused` (src/nn: hand-written forward/backward on OpenBLAS) and `torch` (libtorch autograd,
// the reference). Both keep their state in the same form — the parameters in nn's flat layout
// (tensors named as libtorch names them) and Adam's moments — so checkpoints, the TorchScript
// export and the tests do not care which one trained. Torch-free header.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "nn/actor_critic.h"
#include "nn/ppo_update.h"
#include "sinav/base/rng.h"
#include "sinav/base/thread_pool.h"
#include "sinav/config/experiment_config.h"

namespace sinav::rl {

using UpdateStats = nn::UpdateStats;

// Everything a learner needs to continue exactly where it stopped.
struct LearnerState {
  std::vector<float> params;  // nn::ParamLayout of the config's network
  nn::AdamState adam;
};

class Learner {
 public:
  virtual ~Learner() = default;

  // Deterministic outputs for a batch: mean (batch, 2), value (batch). mask: (batch, rows).
  virtual void act(const float* obs, const float* mask, int batch, float* mean, float* value) = 0;
  virtual std::array<float, 2> log_std() const = 0;
  // Whether the update needs each row's hidden r_prox (RolloutView::targets; ppo.aux_r_prox).
  virtual bool has_aux_head() const { return false; }
  // One PPO update (n_epochs over the rollout in minibatches drawn with rng).
  virtual UpdateStats update(const nn::RolloutView& rollout, Rng& rng) = 0;

  virtual LearnerState state() const = 0;
  // Throws std::runtime_error when the state does not fit the network (another shape).
  virtual void set_state(const LearnerState& state) = 0;
};

// The network shape of an experiment (rows = observation.max_humans), with the aux head when
// ppo.aux_r_prox > 0: its tensors follow the policy's in the flat layout, so the first
// ParamLayout::policy_total floats are the policy libtorch and the TorchScript export hold.
nn::NetShape net_shape(const ExperimentConfig& config);

// The back end of config.train.backend. Initial parameters: libtorch's initialisation seeded with
// train.seed (the same for both back ends). pool: the threads that split each minibatch (may be
// null: one thread).
std::unique_ptr<Learner> make_learner(const ExperimentConfig& config, ThreadPool* pool);

// Writes the TorchScript policy (policy_runner.h) of `params` atomically.
void export_policy(const ExperimentConfig& config, const std::vector<float>& params,
                   const std::string& path);

}  // namespace sinav::rl
