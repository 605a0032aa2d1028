#include "rl/learner.h"

#include "rl/learner_fused.h"
#include "rl/learner_torch.h"
#include "sinav/env/observation.h"

namespace sinav::rl {

nn::NetShape net_shape(const ExperimentConfig& c) {
  nn::NetShape s;
  s.rows = c.env.observation.max_humans;
  s.row_size = c.env.observation.row_size();
  s.robot_part = kRobotFeatures;
  s.hidden = c.policy.lstm_hidden;
  s.policy_layers = c.policy.policy_layers;
  s.value_layers = c.policy.value_layers;
  s.tanh = c.policy.activation == Activation::kTanh;
  s.aux_head = c.ppo.aux_r_prox > 0.0;
  return s;
}

std::unique_ptr<Learner> make_learner(const ExperimentConfig& config, ThreadPool* pool) {
  if (config.train.backend == TrainBackend::kTorch) return make_torch_learner(config);
  return make_fused_learner(config, pool);
}

}  // namespace sinav::rl
