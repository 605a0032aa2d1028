// Calibration of the world's open choices (SPEC §2, docs/calibration.md): every candidate world
// of a plan measured with the crowd alone and with the robots that ignore personal space
// (`straight`, `orca`), on the circle crossing (the training mix of HO and HE crowds) and the
// passing scenes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sinav/eval/metrics.h"
#include "sinav/io/calibration_plan.h"

namespace sinav {

// The returns a learner sees first (issue: "the returns a standing, a random and a straight
// robot get"): one robot behaviour under one reward model, over the plan's episodes.
struct RewardProbe {
  std::string behaviour;  // stand, random (the untrained policy: N(0, e^-1) per action), straight
  std::string reward_model;
  double ep_return = 0.0;   // mean undiscounted return
  double discounted = 0.0;  // mean return discounted with gamma 0.99 from the first step
  double social = 0.0, velocity = 0.0, proxemic = 0.0, navigation = 0.0;  // mean term sums
  double success = 0.0, collision = 0.0;  // shares of the episodes
};

struct CalibrationResult {
  CalibrationWorld world;
  int humans = 0;                     // per circle-crossing episode
  ScenarioMetrics crowd;              // circle_crossing, humans only
  ScenarioMetrics straight, orca;     // circle_crossing with each robot
  ScenarioMetrics prox_straight, prox_orca;      // passing_prox
  ScenarioMetrics noprox_straight, noprox_orca;  // passing_noprox
  std::vector<RewardProbe> probes;               // circle crossing, SI and SA rewards
};

// Runs every world of the plan; `progress` (optional) is told each world's name before it runs.
// A world whose overrides are invalid throws std::invalid_argument naming the world.
std::vector<CalibrationResult> run_calibration(
    const CalibrationPlan& plan, const std::function<void(const std::string&)>& progress = {});

// The tables of docs/calibration.md: the crowd, the robots in the circle crossing, the passing.
std::string calibration_markdown(const CalibrationPlan& plan,
                                 const std::vector<CalibrationResult>& results);

}  // namespace sinav
