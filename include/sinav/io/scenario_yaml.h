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

}  // namespace sinav
