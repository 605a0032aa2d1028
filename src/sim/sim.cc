#include "sinav/sim.h"

#include <algorithm>
#include <cmath>

#include "sinav/thread_pool.h"

namespace sinav {

Vec2 preferred_velocity(const AgentParams& agent, Vec2 pos, bool at_goal, double dt) {
  if (at_goal) return {};
  const Vec2 to_goal = agent.goal - pos;
  const double dist = norm(to_goal);
  if (dist <= 0.0) return {};
  // Do not overshoot the goal within one step.
  const double speed = std::min(agent.v_pref, dist / dt);
  return to_goal * (speed / dist);
}

double orca_combined_radius(const Scene& scene, int i, int j) {
  const AgentParams& a = scene.agents[i];
  const AgentParams& b = scene.agents[j];
  double personal = 0.0;
  if (i != 0 && j != 0) {
    personal = std::max(a.r_prox, b.r_prox);  // a human respects its own space and the other's
  } else if (i != 0) {
    personal = a.r_prox;  // against the robot, a human keeps its own space
  }                       // the robot (i == 0) has no personal space and cannot see the humans'
  // Summed in this order so that orca_agent_velocity's hoisted sum is bit-identical.
  return a.radius + 2.0 * scene.config.safety_margin + b.radius + personal;
}

Vec2 orca_agent_velocity(const Scene& scene, const World& world, int i, const NeighborGrid* grid,
                         AgentScratch& scratch) {
  const AgentParams& agent = scene.agents[i];
  const SimConfig& cfg = scene.config;
  scratch.neighbor_ids.clear();
  if (grid != nullptr) {
    grid->query(world.pos, i, &scratch.neighbor_ids, &scratch.sort_bits);
  } else {
    neighbors_brute_force(world.pos, i, cfg.neighbor_dist, &scratch.neighbor_ids);
  }
  // orca_combined_radius(scene, i, j), with the parts that depend on i only hoisted.
  const size_t count = scratch.neighbor_ids.size();
  scratch.neighbors.resize(count);
  const double base = agent.radius + 2.0 * cfg.safety_margin;
  const bool human = i != 0;
  for (size_t k = 0; k < count; ++k) {
    const int j = scratch.neighbor_ids[k];
    const AgentParams& other = scene.agents[j];
    double personal = 0.0;
    if (human) personal = j != 0 ? std::max(agent.r_prox, other.r_prox) : agent.r_prox;
    scratch.neighbors[k] = {world.pos[j], world.vel[j], base + other.radius + personal};
  }
  OrcaAgent self;
  self.pos = world.pos[i];
  self.vel = world.vel[i];
  self.pref_vel = preferred_velocity(agent, world.pos[i], world.at_goal[i] != 0, cfg.dt);
  self.max_speed = agent.v_pref;
  self.cooperation = i == 0 ? cfg.robot_cooperation : agent.cooperation;
  return orca_velocity(self, scratch.neighbors.data(), scratch.neighbors.size(), cfg.time_horizon,
                       cfg.dt, scratch.orca);
}

bool uses_grid(const Scene& scene) { return scene.num_agents() >= scene.config.grid_threshold; }

void step_world(const Scene& scene, World& world, const RobotMotion& robot, SimWorkspace& ws,
                ThreadPool* pool) {
  const int n = world.num_agents();
  const double dt = scene.config.dt;
  const bool grid = uses_grid(scene);
  // Small crowds are faster on one thread than split across threads.
  ThreadPool* used_pool = (pool != nullptr && grid) ? pool : nullptr;
  const int threads = used_pool != nullptr ? used_pool->num_threads() : 1;
  if (static_cast<int>(ws.per_thread.size()) < threads) ws.per_thread.resize(threads);
  ws.new_vel.resize(n);
  if (grid) ws.grid.build(world.pos, scene.config.neighbor_dist);

  // Phase 1: every human's new velocity from the old state.
  auto compute = [&](int begin, int end, int worker) {
    AgentScratch& scratch = ws.per_thread[worker];
    for (int k = begin; k < end; ++k) {
      const int i = k + 1;
      ws.new_vel[i] =
          scene.agents[i].policy == HumanPolicy::kStatic
              ? Vec2{}
              : orca_agent_velocity(scene, world, i, grid ? &ws.grid : nullptr, scratch);
    }
  };
  if (used_pool != nullptr) {
    used_pool->parallel_for(n - 1, compute);
  } else {
    compute(0, n - 1, 0);
  }
  ws.new_vel[0] = robot.velocity;

  // Phase 2: commit.
  world.robot_heading = robot.heading;
  world.time += dt;
  world.step += 1;
  for (int i = 0; i < n; ++i) {
    world.vel[i] = ws.new_vel[i];
    world.pos[i] += ws.new_vel[i] * dt;
    world.path_length[i] += norm(ws.new_vel[i]) * dt;
    if (!world.at_goal[i] &&
        norm(world.pos[i] - scene.agents[i].goal) <= scene.config.goal_tolerance) {
      world.at_goal[i] = 1;
      world.arrival_time[i] = world.time;
    }
  }
}

}  // namespace sinav
