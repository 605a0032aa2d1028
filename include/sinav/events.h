// What happened in a step, computed once from the committed world and shared by rewards,
// termination and metrics, so they can never disagree (SPEC §1).
#pragma once

#include <vector>

#include "sinav/world.h"

namespace sinav {

struct StepEvents {
  std::vector<int> robot_collisions;   // humans i with surface(0, i) <= 0
  std::vector<int> robot_violations;   // humans i with surface(0, i) < r_prox_i (incl. collisions)
  int human_collisions = 0;            // unordered human pairs with surface <= 0
  int human_violations = 0;            // ordered human pairs (i, j): surface(i, j) < r_prox_i
  bool robot_at_goal = false;          // |p_0 - p_g| <= goal tolerance
  double min_robot_surface = 0.0;      // m, smallest surface distance robot-human (inf if none)

  bool robot_collided() const { return !robot_collisions.empty(); }
  void clear();
};

// Fills *events from the world's current positions.
void compute_events(const Scene& scene, const World& world, StepEvents* events);

}  // namespace sinav
