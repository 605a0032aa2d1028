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

#include "sinav/world.h"

namespace sinav {

Scene load_scene_yaml(const std::string& path);
Scene parse_scene_yaml(const std::string& text, const std::string& source_name);

}  // namespace sinav
