// Experiment configs read strictly from YAML (SPEC §9). Sections, all optional: scenario, sim,
// observation, reward, env, policy, ppo, train. Their keys are declared once, in the field
// tables of config_fields.h; docs/configs.md's tables are generated from them
// (`sinav config keys`).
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

#include "sinav/config/experiment_config.h"

namespace sinav {

// A command-line flag that sets one key ("--steps" -> "train.total_steps=VALUE"): applied after
// the overrides, through the same checks, and errors name the flag.
struct FlagOverride {
  std::string flag;        // "--steps"
  std::string assignment;  // "train.total_steps=2048"
};

// A config error in what the user typed, an override or a flag, not in a file: its message starts
// with that override ("--set reward.r_si: ...") or flag ("--steps: ..."), or, for a rule across
// keys, names the override or flag that set one of them. The CLI exits 2 for it (a usage error).
class OverrideError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An empty path reads no file: the defaults, then the overrides.
ExperimentConfig load_experiment_config(const std::string& path,
                                        const std::vector<std::string>& overrides = {},
                                        const std::vector<FlagOverride>& flags = {});

// `source_name` names the text in errors; a relative scene-file path in scenario.name is resolved
// against its directory (against the working directory when the name comes from an override).
// Throws OverrideError for an error in an override or flag, std::invalid_argument for one in the
// text.
ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source_name,
                                         const std::vector<std::string>& overrides = {},
                                         const std::vector<FlagOverride>& flags = {});

// The fully resolved config, every default filled in; parse_experiment_config of it gives back
// the same config. A scene file is written as an absolute path.
std::string experiment_config_to_yaml(const ExperimentConfig& config);

// `key.path = value` for every field at full precision (a scene file's agents included), without
// the keys in `skip`: two configs train the same run if and only if their fingerprints agree
// (checkpoints store it).
std::string experiment_config_fingerprint(const ExperimentConfig& config,
                                          const std::vector<std::string>& skip = {});

// The override "scenario.name=NAME" with NAME quoted for YAML (a path may hold any character).
std::string scenario_name_override(const std::string& name);

}  // namespace sinav
