#include "sinav/io/calibration_plan.h"

#include <set>
#include <stdexcept>

#include "sinav/io/config_yaml.h"
#include "yaml_strict.h"

namespace sinav {

CalibrationPlan parse_calibration_plan(const std::string& text, const std::string& source_name) {
  const YAML::Node root = io::parse_yaml(text, source_name);
  if (!root.IsMap()) {
    throw std::invalid_argument(io::located(source_name, root,
                                            "a calibration plan must be a map with keys "
                                            "episodes, seed, worlds"));
  }
  io::StrictMap top(root, source_name, "");
  CalibrationPlan plan;
  plan.episodes = top.integer("episodes", plan.episodes, 1, 1000000);
  plan.seed = top.seed("seed", plan.seed);
  const YAML::Node worlds = top.node("worlds");
  if (!worlds.IsSequence() || worlds.size() == 0) {
    top.fail(worlds, "worlds", "must be a non-empty list of worlds");
  }
  std::set<std::string> names;
  for (size_t k = 0; k < worlds.size(); ++k) {
    io::StrictMap w(worlds[k], source_name, "worlds[" + std::to_string(k) + "]");
    CalibrationWorld world;
    world.name = w.text("name", "");
    if (world.name.empty()) w.fail(worlds[k], "name", "is required");
    if (!names.insert(world.name).second) {
      w.fail(w.node("name"), "name", "'" + world.name + "' appears twice");
    }
    world.about = w.text("about", "");
    world.set = io::override_list(w, "set");
    world.circle_set = io::override_list(w, "circle_set");
    w.finish();
    // Every world's overrides are checked now, on both kinds of scene it runs, so a mistake in
    // the last world does not wait for the others' episodes.
    for (const bool circle : {true, false}) {
      std::vector<std::string> overrides{circle ? "scenario.name=circle_crossing"
                                                : "scenario.name=passing_prox"};
      overrides.insert(overrides.end(), world.set.begin(), world.set.end());
      if (circle) overrides.insert(overrides.end(), world.circle_set.begin(), world.circle_set.end());
      try {
        (void)parse_experiment_config("", "world '" + world.name + "'", overrides);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(io::located(
            source_name, worlds[k], "calibration world '" + world.name + "': " + e.what()));
      }
    }
    plan.worlds.push_back(std::move(world));
  }
  top.finish();
  return plan;
}

CalibrationPlan load_calibration_plan(const std::string& path) {
  return parse_calibration_plan(io::read_text_file(path), path);
}

}  // namespace sinav
