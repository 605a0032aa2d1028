// Runs whole episodes of the simulator with a robot policy that needs no learning (`sinav
// simulate`). The env layer runs learned policies; both share the step and the events.
#pragma once

#include <functional>

#include "sinav/base/name_table.h"
#include "sinav/plan/baseline_driver.h"
#include "sinav/sim/events.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {

enum class EpisodeEnd { kRunning, kSuccess, kCollision, kTimeout };

// EpisodeLedger's members, each once: (type, member, name outside C++). The checkpoint's env
// state and Python's info["episode"] are made from this list.
#define SINAV_EPISODE_LEDGER_MEMBERS(X)                                                    \
  X(EpisodeEnd, end, end)                                                                  \
  X(int, steps, steps)                                                                     \
  X(double, ep_return, return)        /* undiscounted sum of the robot's rewards */        \
  X(double, human_return, human_return) /* undiscounted sum of the socially integrated R_SA */ \
  X(double, robot_time, robot_time)   /* s, when the robot's episode ended (or now) */     \
  X(double, robot_path_length, robot_path_length) /* m */                                  \
  X(double, straight_distance, straight_distance) /* m, |goal - start| of the robot */     \
  X(int, proxemic_violations, proxemic_violations) /* (step, human): surface < r_prox_i */ \
  X(int, proxemic_entries, proxemic_entries) /* the same once per intrusion */             \
  X(int, human_human_collisions, human_human_collisions) /* (step, pair) */                \
  X(int, human_human_violations, human_human_violations) /* (step, ordered pair) */

// The episode ledger: the running totals of one robot episode, complete when it ends. One
// function, add_step, keeps it for Env::step and the baseline runner alike; the evaluator's
// EpisodeMetrics extends it (metrics.h), so the counts are never copied field by field.
struct EpisodeLedger {
#define SINAV_MEMBER(type, member, name) type member{};
  SINAV_EPISODE_LEDGER_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER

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
// The same with the caller's driver (a fresh one per episode), which can be asked afterwards what
// it did (BaselineDriver::plans_made).
EpisodeLedger run_baseline_episode(const Scene& scene, BaselineDriver& driver, SimWorkspace& ws,
                                   const StepObserver& observer = nullptr);

const NameTable<EpisodeEnd>& episode_end_names();  // running, success, collision, timeout
inline const char* episode_end_name(EpisodeEnd end) { return episode_end_names().c_str(end); }

}  // namespace sinav
