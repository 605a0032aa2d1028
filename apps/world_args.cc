#include "world_args.h"

#include <stdexcept>

#include "commands.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav::cli {

CLI::Option* add_world_options(CLI::App* sub, WorldArgs* args, const std::string& scenario_help) {
  CLI::Option* scenario =
      sub->add_option("--scenario", args->scenario, scenario_help)->capture_default_str();
  sub->add_option("--humans", args->humans,
                  "number of humans of a random scenario (circle or square crossing)")
      ->check(CLI::Range(1, kMaxHumans));
  sub->add_option("--set", args->sets,
                  "KEY=VALUE config override, e.g. sim.human_robot_space=0 (repeatable; "
                  "docs/configs.md)");
  add_seed_option(sub, "--seed", &args->seed,
                  "seed; episode e of a scenario draws from a stream derived from it");
  return scenario;
}

ScenarioSpec scenario_arg(const std::string& name, const WorldArgs& args) {
  if (args.sets.empty()) {
    try {
      return resolve_scenario(name, args.humans);
    } catch (const ScenarioNameError& e) {
      const bool of_humans = e.key() == ScenarioNameError::Key::kHumans;
      throw UsageError((of_humans ? "--humans: " : "--scenario: ") + std::string(e.what()));
    }
  }
  // With --set the config reader resolves the name, once, with the keys that were typed.
  std::vector<FlagOverride> flags{{"--scenario", scenario_name_override(name)}};
  if (args.humans >= 0) {
    flags.push_back({"--humans", "scenario.humans=" + std::to_string(args.humans)});
  }
  return parse_experiment_config("", "--set", args.sets, flags).env.scenario;
}

}  // namespace sinav::cli
