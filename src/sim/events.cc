#include "sinav/events.h"

#include <limits>

namespace sinav {

void StepEvents::clear() {
  robot_collisions.clear();
  robot_violations.clear();
  human_collisions = 0;
  human_violations = 0;
  robot_at_goal = false;
  min_robot_surface = std::numeric_limits<double>::infinity();
}

void compute_events(const Scene& scene, const World& world, StepEvents* events) {
  events->clear();
  const int n = world.num_agents();
  for (int i = 1; i < n; ++i) {
    const double s = surface_distance(scene, world, 0, i);
    if (s < events->min_robot_surface) events->min_robot_surface = s;
    if (s <= 0.0) events->robot_collisions.push_back(i);
    if (s < scene.agents[i].r_prox || s <= 0.0) events->robot_violations.push_back(i);
  }
  for (int i = 1; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double s = surface_distance(scene, world, i, j);
      if (s <= 0.0) ++events->human_collisions;
      if (s < scene.agents[i].r_prox) ++events->human_violations;
      if (s < scene.agents[j].r_prox) ++events->human_violations;
    }
  }
  events->robot_at_goal =
      norm(world.pos[0] - scene.agents[0].goal) <= scene.config.goal_tolerance;
}

}  // namespace sinav
