// What happened in a step, computed once from the committed world and shared by rewards,
// termination and metrics, so they can never disagree (SPEC §1).
#pragma once

#include <vector>

#include "sinav/sim/world.h"

namespace sinav {

struct StepEvents {
  std::vector<int> robot_collisions;   // humans i with surface(0, i) <= 0
  std::vector<int> robot_violations;   // humans i with surface(0, i) < r_prox_i (incl. collisions)
  std::vector<int> robot_entries;      // the violations of humans whose space the robot was not
                                       // inside at the previous step (or at the episode's start)
  // surface(0, i) per agent i (index 0, the robot itself: inf), this step and the previous one
  // (empty at an episode's start: nobody was close), for rules that ask "entered at this step".
  std::vector<double> robot_surface;
  std::vector<double> robot_surface_before;
  int human_collisions = 0;            // unordered human pairs with surface <= 0
  int human_violations = 0;            // ordered human pairs (i, j): surface(i, j) < r_prox_i
  bool robot_at_goal = false;          // |p_0 - p_g| <= goal tolerance
  double min_robot_surface = 0.0;      // m, smallest surface distance robot-human (inf if none)

  bool robot_collided() const { return !robot_collisions.empty(); }
  // True when the robot is closer than `space` to human i at this step and was not at the
  // previous one (what a reward paid once per entry counts).
  bool robot_entered(int i, double space) const;
  void clear();  // an episode's start
};

// Is a robot at surface distance `surface` inside a personal space of radius r_prox? (A
// collision always is, also with r_prox 0.)
inline bool inside_space(double surface, double r_prox) { return surface < r_prox || surface <= 0.0; }

// Fills *events from the world's current positions. The previous step's events (what *events
// holds on entry; cleared at an episode's start) decide the entries.
void compute_events(const Scene& scene, const World& world, StepEvents* events);

}  // namespace sinav
