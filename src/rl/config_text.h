// A resolved ExperimentConfig as YAML text, for DIR/config.yaml and for checking on --resume that
// the run continues with the same settings. Uses io/config_yaml.h's experiment_config_to_yaml
// when that helper is built; otherwise a local writer with the same section layout.
#pragma once

#include <string>

#include "sinav/experiment_config.h"

namespace sinav::rl {

std::string config_to_yaml(const ExperimentConfig& config);

// The part of the config that must not change across --resume: everything except
// train.total_steps and train.checkpoint_every. (train.threads stays: the PPO update splits each
// minibatch over that many threads, and the summation order changes the last bits.)
std::string config_fingerprint(const ExperimentConfig& config);

}  // namespace sinav::rl
