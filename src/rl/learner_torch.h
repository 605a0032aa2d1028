// The libtorch side of the learners (learner_torch.cc, the only part of them that includes
// torch). Torch-free header.
#pragma once

#include <memory>
#include <vector>

#include "rl/learner.h"

namespace sinav::rl {

// The reference back end (train.backend: torch): rl::ActorCritic and rl::Ppo with autograd.
std::unique_ptr<Learner> make_torch_learner(const ExperimentConfig& config);

// The parameters of rl::ActorCritic as torch initialises it after torch::manual_seed(train.seed),
// in nn's layout.
std::vector<float> torch_initial_params(const ExperimentConfig& config);

}  // namespace sinav::rl
