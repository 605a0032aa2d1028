// Calibration of the world's open choices (SPEC §2, docs/calibration.md): every candidate world
// of a plan measured with the crowd alone and with the robots that ignore personal space
// (`straight`, `orca`), on the circle crossing (the training mix of HO and HE crowds) and the
// passing scenes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sinav/io/calibration_plan.h"
#include "sinav/metrics.h"

namespace sinav {

struct CalibrationResult {
  CalibrationWorld world;
  int humans = 0;                     // per circle-crossing episode
  ScenarioMetrics crowd;              // circle_crossing, humans only
  ScenarioMetrics straight, orca;     // circle_crossing with each robot
  ScenarioMetrics prox_straight, prox_orca;      // passing_prox
  ScenarioMetrics noprox_straight, noprox_orca;  // passing_noprox
};

// Runs every world of the plan; `progress` (optional) is told each world's name before it runs.
// A world whose overrides are invalid throws std::invalid_argument naming the world.
std::vector<CalibrationResult> run_calibration(
    const CalibrationPlan& plan, const std::function<void(const std::string&)>& progress = {});

// The tables of docs/calibration.md: the crowd, the robots in the circle crossing, the passing.
std::string calibration_markdown(const CalibrationPlan& plan,
                                 const std::vector<CalibrationResult>& results);

}  // namespace sinav
