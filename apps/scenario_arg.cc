#include "scenario_arg.h"

#include <stdexcept>

#include "commands.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav::cli {

ScenarioSpec scenario_arg(const std::string& name, int humans,
                          const std::vector<std::string>& sets) {
  ScenarioSpec spec;
  // The name first, so that an unknown one is a usage error and a bad scene file a runtime one.
  const bool is_file = is_scene_path(name);
  try {
    spec = resolve_scenario(name, humans);
  } catch (const std::invalid_argument& e) {
    if (is_file) throw std::runtime_error(e.what());
    throw UsageError(e.what());
  }
  if (sets.empty()) return spec;
  std::vector<std::string> overrides{scenario_name_override(name)};
  if (humans >= 0) overrides.push_back("scenario.humans=" + std::to_string(humans));
  overrides.insert(overrides.end(), sets.begin(), sets.end());
  return parse_experiment_config("", "--set", overrides).env.scenario;
}

}  // namespace sinav::cli
