// The fused back end of the learners (train.backend: fused): nn::ActorCritic and nn::PpoUpdate on
// a flat parameter array, its initial parameters libtorch's (learner_torch.h). Torch-free header.
#pragma once

#include <memory>

#include "rl/learner.h"

namespace sinav::rl {

// pool: the threads that split each batch (may be null: one thread).
std::unique_ptr<Learner> make_fused_learner(const ExperimentConfig& config, ThreadPool* pool);

}  // namespace sinav::rl
