// The options of every command that runs episodes in a world (`simulate`, `eval`, `render`):
// --scenario NAME, --humans N, --set KEY=VALUE (the world's config keys, e.g.
// sim.human_robot_space=0) and --seed, and the ScenarioSpec they make: the name through the
// scenario catalogue, with --set through the strict config reader.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sinav/env/scenario.h"

namespace sinav::cli {

struct WorldArgs {
  explicit WorldArgs(std::string default_scenario) : scenario(std::move(default_scenario)) {}
  std::string scenario;
  int humans = -1;                // --humans, -1: the scenario's own number
  std::vector<std::string> sets;  // --set KEY=VALUE
  uint64_t seed = 0;
};

// Adds --scenario (its help `scenario_help`, its default args->scenario), --humans, --set and
// --seed to `sub`. Returns the --scenario option.
CLI::Option* add_world_options(CLI::App* sub, WorldArgs* args, const std::string& scenario_help);

// The scenario `name` (one of a comma-separated --scenario) in the world of `args`. Throws
// UsageError (or OverrideError, with --set) naming --scenario for a name not in the catalogue and
// --humans for a number of humans that does not fit it, OverrideError naming the --set for a bad
// override (exit 2, as in `sinav train`), std::runtime_error for a scene file or recording that
// cannot be read (exit 1).
ScenarioSpec scenario_arg(const std::string& name, const WorldArgs& args);

}  // namespace sinav::cli
