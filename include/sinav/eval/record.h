// A recorded episode: the scene and the world at every step, with the step's violations. Made by
// the evaluator (eval/evaluate.h) and drawn by the figures and the HTML replay (viz/).
#pragma once

#include <vector>

#include "sinav/env/episode.h"
#include "sinav/sim/world.h"

namespace sinav {

struct RecordedStep {
  World world;                        // state after the step (frame 0: the initial state)
  std::vector<int> robot_violations;  // humans whose personal space the robot is inside
  std::vector<int> robot_entries;     // of them, those it was not inside at the step before
  bool robot_active = true;           // false after the robot's episode ended (humans walk on)
};

struct EpisodeRecord {
  Scene scene;
  std::vector<RecordedStep> steps;    // steps[0] is the initial state
  EpisodeEnd end = EpisodeEnd::kRunning;
  std::string policy;                 // label for legends, e.g. "socially integrated" or "orca"
};

}  // namespace sinav
