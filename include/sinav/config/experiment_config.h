// An experiment: the environment plus the learning settings (config/learning.h; SPEC §7, Table
// I). Read strictly from YAML by io/config_yaml.h; every field has a default, a unit and a range.
#pragma once

#include <cstdint>

#include "sinav/config/learning.h"
#include "sinav/env/env.h"

namespace sinav {

struct ExperimentConfig;
// The human-robot space share of the episodes that start after `steps` env steps of a run.
double world_warmup_share(const ExperimentConfig& config, int64_t steps);

struct ExperimentConfig {
  EnvConfig env;
  PolicyConfig policy;
  PpoConfig ppo;
  TrainConfig train;

  void validate() const;  // cross-field checks (e.g. n_steps divisible by num_envs)
};

}  // namespace sinav
