#include "sinav/sim/events.h"

#include <limits>

namespace sinav {
namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

// The counts of one step, leaving the distances (the next step's "before") alone.
void clear_step(StepEvents* e) {
  e->robot_collisions.clear();
  e->robot_violations.clear();
  e->robot_entries.clear();
  e->human_collisions = 0;
  e->human_violations = 0;
  e->robot_at_goal = false;
  e->min_robot_surface = kFar;
}

}  // namespace

void StepEvents::clear() {
  clear_step(this);
  robot_surface.clear();
  robot_surface_before.clear();
}

bool StepEvents::robot_entered(int i, double space) const {
  const double now = i < static_cast<int>(robot_surface.size()) ? robot_surface[i] : kFar;
  const double before =
      i < static_cast<int>(robot_surface_before.size()) ? robot_surface_before[i] : kFar;
  return inside_space(now, space) && !inside_space(before, space);
}

void compute_events(const Scene& scene, const World& world, StepEvents* events) {
  // The distances of the step that was current until now become "before" (the swap keeps both
  // buffers, so a running episode does not allocate).
  events->robot_surface_before.swap(events->robot_surface);
  clear_step(events);
  const int n = world.num_agents();
  events->robot_surface.assign(n, kFar);
  for (int i = 1; i < n; ++i) {
    if (!agent_present(scene, world.step, i)) continue;  // far away, for the entry test too
    const double s = surface_distance(scene, world, 0, i);
    events->robot_surface[i] = s;
    if (s < events->min_robot_surface) events->min_robot_surface = s;
    if (s <= 0.0) events->robot_collisions.push_back(i);
    if (inside_space(s, scene.agents[i].r_prox)) {
      events->robot_violations.push_back(i);
      if (events->robot_entered(i, scene.agents[i].r_prox)) events->robot_entries.push_back(i);
    }
  }
  for (int i = 1; i < n; ++i) {
    if (!agent_present(scene, world.step, i)) continue;
    for (int j = i + 1; j < n; ++j) {
      if (!agent_present(scene, world.step, j)) continue;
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
