// Runs whole episodes of the simulator with a robot policy that needs no learning (`sinav
// simulate`). The env layer runs learned policies; both share the step and the events.
#pragma once

#include <functional>

#include "sinav/events.h"
#include "sinav/robot.h"
#include "sinav/sim.h"

namespace sinav {

enum class EpisodeEnd { kRunning, kSuccess, kCollision, kTimeout };

// The episode ledger: the running totals of one robot episode, complete when it ends. One
// function, add_step, keeps it for Env::step and the baseline runner alike; the evaluator's
// EpisodeMetrics extends it (metrics.h), so the counts are never copied field by field.
struct EpisodeLedger {
  EpisodeEnd end = EpisodeEnd::kRunning;
  int steps = 0;
  double ep_return = 0.0;          // undiscounted sum of the robot's rewards (0 without a reward)
  double human_return = 0.0;       // undiscounted sum of the socially integrated R_SA
  double robot_time = 0.0;         // s, when the robot's episode ended (or now)
  double robot_path_length = 0.0;  // m
  double straight_distance = 0.0;  // m, |goal - start| of the robot
  int proxemic_violations = 0;     // (step, human) pairs with surface(0, i) < r_prox_i
  int proxemic_entries = 0;        // the same counted once per intrusion (events.robot_entries)
  int human_human_collisions = 0;  // (step, pair) counts
  int human_human_violations = 0;  // (step, ordered pair) counts

  // After one step: the step's events (events.h), the robot's end state after it, and the
  // step's rewards.
  void add_step(const World& world, const StepEvents& events, EpisodeEnd end_after,
                double reward = 0.0, double human_reward = 0.0);
};

// Called after the initial state (events empty) and after every step.
using StepObserver = std::function<void(const World&, const StepEvents*)>;

// The robot's end state after a step: collision wins over success (both in one step is a crash),
// then success, then timeout.
EpisodeEnd robot_episode_end(const Scene& scene, const World& world, const StepEvents& events);

// Steps the scene with a baseline robot policy until the robot succeeds, collides or times out.
EpisodeLedger run_baseline_episode(const Scene& scene, BaselinePolicy policy, SimWorkspace& ws,
                                  const StepObserver& observer = nullptr);

const char* episode_end_name(EpisodeEnd end);

}  // namespace sinav
