// The --policy argument (orca | straight | ... | MODEL.pt) with --shield and --inference, as
// `sinav eval` and `sinav render` take them, turned into a RobotPolicy.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "sinav/eval/evaluate.h"

namespace sinav::cli {

struct PolicyArgs {
  std::string policy = "orca";
  bool shield = false;              // the safety shield around the policy (eval/shielded_policy.h)
  std::string inference = "fused";  // how a model file acts: fused | torchscript (rl/policy_file.h)
};

// Adds --policy, --shield and --inference to `sub`.
void add_policy_options(CLI::App* sub, PolicyArgs* args);

// Throws UsageError for an unknown name, std::runtime_error for a bad model file. Baselines
// ignore `inference`.
RobotPolicy load_robot_policy(const PolicyArgs& args);

// Throws UsageError, before any episode, when a planning robot in what was typed cannot act on
// the scenario: `policy` (`oracle` and `oracle_seen`: the holonomic robot among replayed people;
// them and `predictive`: a robot step the planner's grid takes) or, with `shield`, the shield's
// plan. `flag` names the option (--policy, --robot) in the message.
void check_planners_apply(const std::string& flag, const std::string& policy, bool shield,
                          const ScenarioSpec& spec);

}  // namespace sinav::cli
