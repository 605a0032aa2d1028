// Builders of real EpisodeRecords for the figure and replay tests: the simulator runs a baseline
// robot policy on a built-in scenario, then the humans walk on with the robot parked.
#pragma once

#include <cstdint>
#include <string>

#include "sinav/env/episode.h"
#include "sinav/env/scenario.h"
#include "sinav/eval/record.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav::test {

// human_cooperation >= 0 overrides the humans' c (0: they do not avoid the robot, so an `orca`
// robot without personal space walks through their personal spaces).
inline EpisodeRecord record_episode(const std::string& scenario, BaselinePolicy policy,
                                    uint64_t seed, double human_cooperation = -1.0,
                                    int walk_on_steps = 200) {
  EpisodeRecord rec;
  rec.scene = make_scene(named_scenario(scenario), seed);
  if (human_cooperation >= 0.0) {
    for (int i = 1; i < rec.scene.num_agents(); ++i) {
      rec.scene.agents[i].cooperation = human_cooperation;
    }
  }
  rec.policy = policy == BaselinePolicy::kOrca ? "orca" : "straight";
  SimWorkspace ws;
  const EpisodeLedger stats =
      run_baseline_episode(rec.scene, policy, ws, [&rec](const World& w, const StepEvents* ev) {
        RecordedStep s;
        s.world = w;
        if (ev != nullptr) s.robot_violations = ev->robot_violations;
        rec.steps.push_back(std::move(s));
      });
  rec.end = stats.end;
  // The humans walk on after the robot's end (SPEC §8), the robot parked where it stopped.
  World w = rec.steps.back().world;
  for (int k = 0; k < walk_on_steps; ++k) {
    bool all_home = true;
    for (int i = 1; i < w.num_agents(); ++i) all_home = all_home && w.at_goal[i] != 0;
    if (all_home) break;
    step_world(rec.scene, w, RobotMotion{Vec2{}, w.robot_heading}, ws);
    RecordedStep s;
    s.world = w;
    s.robot_active = false;
    rec.steps.push_back(std::move(s));
  }
  return rec;
}

}  // namespace sinav::test
