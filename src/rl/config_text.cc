#include "rl/config_text.h"

#include "sinav/io/config_yaml.h"

namespace sinav::rl {

std::string config_to_yaml(const ExperimentConfig& config) {
  return experiment_config_to_yaml(config);
}

std::string config_fingerprint(const ExperimentConfig& config) {
  // The length of a run and how often it checkpoints may change on resume; nothing else may.
  return experiment_config_fingerprint(config, {"train.total_steps", "train.checkpoint_every"});
}

}  // namespace sinav::rl
