#include "sinav/episode.h"

namespace sinav {

EpisodeEnd robot_episode_end(const Scene& scene, const World& world, const StepEvents& events) {
  if (events.robot_collided()) return EpisodeEnd::kCollision;
  if (events.robot_at_goal) return EpisodeEnd::kSuccess;
  // A small epsilon so that accumulated time lands on the limit step, not one after it.
  if (world.time >= scene.time_limit - 1e-9) return EpisodeEnd::kTimeout;
  return EpisodeEnd::kRunning;
}

EpisodeStats run_baseline_episode(const Scene& scene, BaselinePolicy policy, SimWorkspace& ws,
                                  const StepObserver& observer) {
  World world = initial_world(scene);
  StepEvents events;
  if (ws.per_thread.empty()) ws.per_thread.resize(1);
  if (observer) observer(world, nullptr);
  EpisodeStats stats;
  while (stats.end == EpisodeEnd::kRunning) {
    const Vec2 desired = baseline_desired_velocity(policy, scene, world, ws.per_thread[0]);
    const RobotMotion motion =
        robot_motion_from_action(scene, world, action_toward(scene, world, desired));
    step_world(scene, world, motion, ws);
    compute_events(scene, world, &events);
    stats.steps += 1;
    stats.proxemic_violations += static_cast<int>(events.robot_violations.size());
    stats.human_human_collisions += events.human_collisions;
    stats.human_human_violations += events.human_violations;
    stats.end = robot_episode_end(scene, world, events);
    if (observer) observer(world, &events);
  }
  stats.robot_time = world.time;
  stats.robot_path_length = world.path_length[0];
  return stats;
}

const char* episode_end_name(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kRunning: return "running";
    case EpisodeEnd::kSuccess: return "success";
    case EpisodeEnd::kCollision: return "collision";
    case EpisodeEnd::kTimeout: return "timeout";
  }
  return "?";
}

}  // namespace sinav
