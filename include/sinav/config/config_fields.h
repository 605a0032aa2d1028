// The field tables of the learning settings (policy, ppo, train) and of the whole experiment
// config. The environment's own tables are in env/env_fields.h; docs/configs.md's tables are made
// from both (io/config_docs.h).
#pragma once

#include <string>
#include <vector>

#include "sinav/base/fields.h"
#include "sinav/config/experiment_config.h"
#include "sinav/env/env_fields.h"

namespace sinav {

void for_each_field(PolicyConfig& p, FieldVisitor& v);
void for_each_field(PpoConfig& p, FieldVisitor& v);
void for_each_field(TrainConfig& t, FieldVisitor& v);
// Every section of an experiment config after `scenario` (whose name picks the fields
// for_each_field(ScenarioSpec&) visits), in the order `sinav config show` writes them: sim,
// observation, reward, env, policy, ppo, train.
void for_each_field(ExperimentConfig& c, FieldVisitor& v);

}  // namespace sinav
