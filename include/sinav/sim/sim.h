// The world step (SPEC §1-3): humans run ORCA with personal space and cooperation, the robot moves
// by its kinematics, and the step is two-phase — every new velocity is computed from the old state
// of all agents, then all are committed — so results do not depend on agent order or threads.
#pragma once

#include <cstdint>
#include <vector>

#include "sinav/sim/neighbors.h"
#include "sinav/sim/orca.h"
#include "sinav/sim/world.h"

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

// Preferred velocity of agent i (SPEC §2): v_pref toward its current target, shortened so as not
// to overshoot it in one step; zero once it stands at its goal (HumanAtGoal::kStop).
Vec2 preferred_velocity(const Scene& scene, const World& world, int i);

// The ORCA combined radius agent i plans with against agent j: the true radii, the safety margin
// on both, and the personal space of sim.human_human_space / sim.human_robot_space (SPEC §2).
double orca_combined_radius(const Scene& scene, int i, int j);

// The ORCA time horizon agent i uses against agent j (sim.human_robot_horizon for a human
// against the robot, sim.time_horizon otherwise).
double orca_time_horizon(const Scene& scene, int i, int j);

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
