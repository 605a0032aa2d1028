// A resolved ExperimentConfig as YAML text, for DIR/config.yaml, and its fingerprint, for checking
// on --resume that the run continues with the same settings. Both are io/config_yaml.h's writers
// (visitors of the field tables), so they cover every key.
#pragma once

#include <string>

#include "sinav/config/experiment_config.h"

namespace sinav::rl {

std::string config_to_yaml(const ExperimentConfig& config);

// The part of the config that must not change across --resume: everything except
// train.total_steps and train.checkpoint_every. (train.threads stays: the PPO update splits each
// minibatch over that many threads, and the summation order changes the last bits.)
std::string config_fingerprint(const ExperimentConfig& config);

}  // namespace sinav::rl
