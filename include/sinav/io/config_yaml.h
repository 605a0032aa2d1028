// Experiment configs read strictly from YAML (SPEC §9; every key, default, unit and range in
// docs/configs.md). Sections, all optional:
//
//   scenario:    {name, humans, humans_distribution: {...}, robot: {...}, circle_radius, ...}
//   sim:         SimConfig (dt, time_horizon, ...)
//   observation: {history, max_humans, ego_frame}
//   reward:      {model, weighting, R_g, R_c, R_time, R_gd1, R_gd2, R_v, R_prox, r_si, r_0prox}
//   env:         {invalid_action}
//   policy:      {lstm_hidden, policy_layers, value_layers, activation, log_std_init}
//   ppo:         {learning_rate, n_steps, batch_size, n_epochs, gamma, gae_lambda, clip_range,
//                 vf_coef, ent_coef, max_grad_norm, normalize_advantage}
//   train:       {total_steps, num_envs, threads, seed, checkpoint_every, reward_warmup_steps}
//
// Overrides "key.path=value" (value in YAML syntax, e.g. "reward.r_si=2.0",
// "policy.policy_layers=[128, 128]") are applied to the YAML tree before the strict reading, so
// they pass the same checks.
//
// Every error is a std::invalid_argument naming where ("FILE:LINE" or "--set key.path"), the full
// key path and what is allowed; an unknown key lists the allowed keys.
#pragma once

#include <string>
#include <vector>

#include "sinav/experiment_config.h"

namespace sinav {

ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides = {});

// `source_name` names the text in errors; a relative scene-file path in scenario.name is resolved
// against its directory (against the working directory when the name comes from an override).
ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source_name,
                                         const std::vector<std::string>& overrides = {});

// The fully resolved config, every default filled in; parse_experiment_config of it gives back
// the same config. A scene file is written as an absolute path.
std::string experiment_config_to_yaml(const ExperimentConfig& config);

}  // namespace sinav
