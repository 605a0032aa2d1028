// Runs whole episodes of the simulator with a robot policy that needs no learning (`sinav
// simulate`). The env layer runs learned policies; both share the step and the events.
#pragma once

#include <functional>

#include "sinav/events.h"
#include "sinav/robot.h"
#include "sinav/sim.h"

namespace sinav {

enum class EpisodeEnd { kRunning, kSuccess, kCollision, kTimeout };

struct EpisodeStats {
  EpisodeEnd end = EpisodeEnd::kRunning;
  int steps = 0;
  double robot_time = 0.0;           // s, at the end of the episode
  double robot_path_length = 0.0;    // m
  int proxemic_violations = 0;       // (step, human) pairs with surface(0, i) < r_prox_i
  int human_human_collisions = 0;    // (step, pair) counts
  int human_human_violations = 0;    // (step, ordered pair) counts
};

// Called after the initial state (events empty) and after every step.
using StepObserver = std::function<void(const World&, const StepEvents*)>;

// The robot's end state after a step: collision wins over success (both in one step is a crash),
// then success, then timeout.
EpisodeEnd robot_episode_end(const Scene& scene, const World& world, const StepEvents& events);

// Steps the scene with a baseline robot policy until the robot succeeds, collides or times out.
EpisodeStats run_baseline_episode(const Scene& scene, BaselinePolicy policy, SimWorkspace& ws,
                                  const StepObserver& observer = nullptr);

const char* episode_end_name(EpisodeEnd end);

}  // namespace sinav
