// The world step (SPEC §1-3): humans run ORCA with personal space and cooperation, the robot moves
// by its kinematics, and the step is two-phase — every new velocity is computed from the old state
// of all agents, then all are committed — so results do not depend on agent order or threads.
#pragma once

#include <cstdint>
#include <vector>

#include "sinav/neighbors.h"
#include "sinav/orca.h"
#include "sinav/world.h"

namespace sinav {

class ThreadPool;

// The robot's motion for one step in physical units.
struct RobotMotion {
  Vec2 velocity;         // m/s
  double heading = 0.0;  // rad, heading after the step
};

// Per-thread scratch for the ORCA solves.
struct AgentScratch {
  std::vector<int> neighbor_ids;
  std::vector<uint64_t> sort_bits;  // NeighborGrid::query scratch
  std::vector<OrcaNeighbor> neighbors;
  OrcaScratch orca;
};

// Everything a step needs besides the scene and the world; reused across steps, never shared
// between two worlds stepped at once.
struct SimWorkspace {
  std::vector<AgentScratch> per_thread;  // (threads)
  std::vector<Vec2> new_vel;             // m/s, (n)
  NeighborGrid grid;
};

// Preferred velocity of a human (SPEC §2): v_pref toward the goal, shortened so as not to
// overshoot it in one step; zero once the agent is at its goal.
Vec2 preferred_velocity(const AgentParams& agent, Vec2 pos, bool at_goal, double dt);

// The ORCA combined radius agent i plans with against agent j (true radii, personal space as
// SPEC §2, plus the safety margin on both radii).
double orca_combined_radius(const Scene& scene, int i, int j);

// ORCA velocity of agent i (a human, or the robot for the `orca` robot policy) from the state in
// `world`. `grid` may be null (brute-force neighbour search).
Vec2 orca_agent_velocity(const Scene& scene, const World& world, int i, const NeighborGrid* grid,
                         AgentScratch& scratch);

// Whether a step of this scene uses the grid (true) or brute force (false).
bool uses_grid(const Scene& scene);

// Advances the world by one dt: humans' velocities from the old state, then commit humans and
// the robot's motion. Updates time, path lengths and at-goal flags. `pool` may be null.
void step_world(const Scene& scene, World& world, const RobotMotion& robot, SimWorkspace& ws,
                ThreadPool* pool = nullptr);

}  // namespace sinav
