// What a training run will allocate, estimated from its config before anything is allocated, so
// that a config too large for the machine fails naming the keys that drive its size instead of
// ending in std::bad_alloc. Torch-free.
#pragma once

#include <cstdint>
#include <string>

#include "sinav/config/experiment_config.h"

namespace sinav::rl {

struct MemoryEstimate {
  double rollout_bytes = 0;  // ppo.n_steps observations (+ masks) and the envs' buffers
  double network_bytes = 0;  // parameters, gradients and Adam's two moments
  double batch_bytes = 0;    // one minibatch's activations through the LSTM and the MLPs
  double total() const { return rollout_bytes + network_bytes + batch_bytes; }
};

MemoryEstimate training_memory(const ExperimentConfig& config);

// Throws std::invalid_argument naming the sizes and keys when the estimate exceeds `limit_bytes`
// (default: the machine's physical memory).
void check_training_memory(const ExperimentConfig& config, double limit_bytes = -1.0);

}  // namespace sinav::rl
