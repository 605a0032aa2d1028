// A calibration plan (`sinav calibrate PLAN.yaml`, docs/calibration.md): candidate worlds, each a
// list of config overrides, measured with the crowd alone and with the non-learning robots.
//
//   episodes: 100          # per scenario and robot
//   seed: 1000             # episode e of every scenario uses mix_seed(seed, e)
//   worlds:
//     - name: collision_only
//       about: humans avoid only collisions with the robot
//       set: [sim.human_robot_space=0]          # every scenario
//       circle_set: [scenario.goals=uniform]    # the circle crossing only
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sinav {

struct CalibrationWorld {
  std::string name;
  std::string about;                    // one line for the report
  std::vector<std::string> set;         // "key.path=value" overrides for every scenario
  std::vector<std::string> circle_set;  // overrides for the circle crossing only (scenario.*)
};

struct CalibrationPlan {
  int episodes = 100;
  uint64_t seed = 1000;
  std::vector<CalibrationWorld> worlds;
};

// Strict reading (unknown keys, wrong types and duplicate world names are errors naming file:line).
CalibrationPlan load_calibration_plan(const std::string& path);
CalibrationPlan parse_calibration_plan(const std::string& text, const std::string& source_name);

}  // namespace sinav
