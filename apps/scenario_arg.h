// Turns --scenario NAME, --humans N and --set KEY=VALUE (the world's config keys, e.g.
// sim.human_robot_space=0) into a ScenarioSpec, through the strict config reader.
#pragma once

#include <string>
#include <vector>

#include "sinav/env/scenario.h"

namespace sinav::cli {

// Throws UsageError for an unknown scenario name, OverrideError naming the --set for a bad
// override (exit 2, as in `sinav train`), std::runtime_error for a bad scene file.
ScenarioSpec scenario_arg(const std::string& name, int humans, const std::vector<std::string>& sets);

}  // namespace sinav::cli
