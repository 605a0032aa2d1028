// The field tables of the learning settings (policy, ppo, train) and of the whole experiment
// config, and the docs generator over every table. The environment's own tables are in
// env/env_fields.h.
#pragma once

#include <string>
#include <vector>

#include "sinav/base/fields.h"
#include "sinav/config/experiment_config.h"
#include "sinav/env/env_fields.h"

namespace sinav {

const std::vector<std::string>& activation_names();     // relu, tanh
const std::vector<std::string>& train_backend_names();  // fused, torch

void for_each_field(PolicyConfig& p, FieldVisitor& v);
void for_each_field(PpoConfig& p, FieldVisitor& v);
void for_each_field(TrainConfig& t, FieldVisitor& v);
// Every section of an experiment config after `scenario` (whose name picks the fields
// for_each_field(ScenarioSpec&) visits), in the order `sinav config show` writes them: sim,
// observation, reward, env, policy, ppo, train.
void for_each_field(ExperimentConfig& c, FieldVisitor& v);

// docs/configs.md's table of one section ("sim", "reward", "scenario.humans_distribution", ...):
// key, default, unit, allowed, meaning, from the field table and a default-constructed config.
std::string config_keys_markdown(const std::string& section);
const std::vector<std::string>& config_sections_with_tables();

}  // namespace sinav
