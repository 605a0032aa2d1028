// Scenes read from YAML files (SPEC §4). Format (docs/scenarios.md):
//
//   robot:  {start: [-5, 0], goal: [5, 0], v_pref: 1.0, radius: 0.3}
//   humans:
//     - {start: [3, 0.2], goal: [-7, 0.2], v_pref: 0.8, r_prox: 0.5, c: 0.5, policy: orca}
//   time_limit: 30      # optional, s; default 2 |goal - start| / v_pref + 10
//   sim: {dt: 0.2, ...} # optional SimConfig overrides
//
// Errors name the file, the line and the key (std::invalid_argument).
#pragma once

#include <string>

#include "sinav/env/scenario.h"
#include "sinav/sim/world.h"

namespace sinav {

Scene load_scene_yaml(const std::string& path);
Scene parse_scene_yaml(const std::string& text, const std::string& source_name);

// Whether a scenario name is a scene file's path (ends in .yaml or .yml): the one test for it.
bool is_scene_path(const std::string& name);

// Whether a YAML file holds a scene (top-level robot or humans, no experiment sections) rather
// than an experiment config. False for a file that cannot be read or parsed.
bool is_scene_file(const std::string& path);

// Whether a scenario name is a mixture of scenarios: parts joined by '+'.
bool is_mixture_name(const std::string& name);

// A mixture (ScenarioMixture) from its name: parts joined by '+', each a built-in or recorded
// scenario name with an optional weight `*W` (W > 0, default 1), e.g. `circle_crossing*3+hotel+
// univ+zara1+zara2`: 3/7 of the episodes in the circle crossing, 1/7 in each scene. Throws
// std::invalid_argument naming the part that is wrong.
ScenarioSpec mixture_scenario(const std::string& name);

// A built-in scenario (scenario_by_name), a recorded scene, a mixture or, for a scene path, the
// file's agents and time limit as a FileScenario with its sim section as the spec's SimConfig.
// num_humans < 0 keeps the count; a scene file's count cannot change. Throws std::invalid_argument
// naming the name or the file.
ScenarioSpec resolve_scenario(const std::string& name, int num_humans = -1);

}  // namespace sinav
