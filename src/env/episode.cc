#include "sinav/env/episode.h"

namespace sinav {

EpisodeEnd robot_episode_end(const Scene& scene, const World& world, const StepEvents& events) {
  if (events.robot_collided()) return EpisodeEnd::kCollision;
  if (events.robot_at_goal) return EpisodeEnd::kSuccess;
  // A small epsilon so that accumulated time lands on the limit step, not one after it.
  if (world.time >= scene.time_limit - 1e-9) return EpisodeEnd::kTimeout;
  return EpisodeEnd::kRunning;
}

void EpisodeLedger::add_step(const World& world, const StepEvents& events, EpisodeEnd end_after,
                             double reward, double human_reward) {
  steps += 1;
  ep_return += reward;
  human_return += human_reward;
  proxemic_violations += static_cast<int>(events.robot_violations.size());
  proxemic_entries += static_cast<int>(events.robot_entries.size());
  human_human_collisions += events.human_collisions;
  human_human_violations += events.human_violations;
  robot_time = world.time;
  robot_path_length = world.path_length[0];
  end = end_after;
}

EpisodeLedger run_baseline_episode(const Scene& scene, BaselinePolicy policy, SimWorkspace& ws,
                                   const StepObserver& observer) {
  BaselineDriver driver(policy);
  return run_baseline_episode(scene, driver, ws, observer);
}

EpisodeLedger run_baseline_episode(const Scene& scene, BaselineDriver& driver, SimWorkspace& ws,
                                   const StepObserver& observer) {
  World world = initial_world(scene);
  StepEvents events;
  if (ws.per_thread.empty()) ws.per_thread.resize(1);
  if (observer) observer(world, nullptr);
  EpisodeLedger stats;
  stats.straight_distance = norm(scene.agents[0].goal - scene.agents[0].start);
  while (stats.end == EpisodeEnd::kRunning) {
    const Vec2 desired = driver.desired_velocity(scene, world);
    const RobotMotion motion =
        robot_motion_from_action(scene, world, action_toward(scene, world, desired));
    step_world(scene, world, motion, ws);
    compute_events(scene, world, &events);
    stats.add_step(world, events, robot_episode_end(scene, world, events));
    if (observer) observer(world, &events);
  }
  return stats;
}

const NameTable<EpisodeEnd>& episode_end_names() {
  static const NameTable<EpisodeEnd> names("episode end",
                                           {"running", "success", "collision", "timeout"});
  return names;
}

}  // namespace sinav
