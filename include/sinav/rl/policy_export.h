// A policy network trained outside sinav (Stable-Baselines3 with sinav.sb3's extractor), given as
// named tensors, written as model.pt exactly as `sinav train` writes its own: the same script,
// attributes, content hash and seal, so `sinav eval`, `render` and the reports load it like any
// other model. Torch-free header (implemented with libtorch, src/rl/policy_export.cc).
#pragma once

#include <string>
#include <vector>

#include "sinav/config/experiment_config.h"

namespace sinav {

// One tensor of the network, by libtorch's name in rl::ActorCritic (nn::param_layout):
// lstm.weight_ih_l0 (4H, F), lstm.weight_hh_l0 (4H, H), lstm.bias_ih_l0 (4H), lstm.bias_hh_l0
// (4H); pi0.weight (out, in), pi0.bias (out), ..., pi_out.weight (2, in), pi_out.bias (2); the
// same for v0, ..., v_out (1, in); log_std (2).
struct NamedTensor {
  std::string name;
  std::vector<long> shape;
  std::vector<float> values;  // row-major, as many as the shape holds
};

// config: the env the network was trained on (observation, kinematics, reward model: the model
// file's attributes) and its shape (policy.lstm_hidden, policy_layers, value_layers, activation).
// Every tensor of that network must be given once, with its shape, finite. Throws
// std::invalid_argument naming the tensor that is missing, unknown, repeated, of another shape or
// not finite; writes `path` atomically.
void export_named_policy(const ExperimentConfig& config, const std::vector<NamedTensor>& tensors,
                         const std::string& path);

}  // namespace sinav
