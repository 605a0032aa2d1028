#include "sinav/sim/sim.h"

#include <algorithm>
#include <cmath>

#include "sinav/base/thread_pool.h"

namespace sinav {

Vec2 preferred_velocity(const Scene& scene, const World& world, int i) {
  if (is_recorded(scene, i)) {
    // Toward where the recording has it at the next step, at most v_pref.
    const Track& t = scene.tracks[i];
    const int64_t next = world.step + 1 - t.first_step;
    if (next < 1 || next >= static_cast<int64_t>(t.pos.size())) return {};
    const Vec2 v = (t.pos[next] - world.pos[i]) * (1.0 / scene.config.dt);
    const double speed = norm(v);
    const double v_max = scene.agents[i].v_pref;
    return speed > v_max ? v * (v_max / speed) : v;
  }
  const bool returns = i != 0 && scene.config.human_at_goal == HumanAtGoal::kReturn;
  if (world.at_goal[i] && !returns) return {};
  const Vec2 to_target = current_target(scene, world, i) - world.pos[i];
  const double dist = norm(to_target);
  if (dist <= 0.0) return {};
  // Do not overshoot the target within one step.
  const double speed = std::min(scene.agents[i].v_pref, dist / scene.config.dt);
  return to_target * (speed / dist);
}

namespace {

// The personal space (surface distance beyond the radii) human i keeps from human j.
double human_human_space(HumanHumanSpace rule, double own, double other) {
  switch (rule) {
    case HumanHumanSpace::kMax: return std::max(own, other);
    case HumanHumanSpace::kOwn: return own;
    case HumanHumanSpace::kSum: return own + other;
  }
  return own;
}

// The personal space agent i keeps from agent j: between humans by the human-human rule, a share
// of its own against the robot, none for the robot (it has none and cannot see the humans').
double personal_space(const Scene& scene, int i, int j) {
  if (i == 0) return 0.0;
  const double own = scene.agents[i].r_prox;
  if (j == 0) return scene.config.human_robot_space * own;
  return human_human_space(scene.config.human_human_space, own, scene.agents[j].r_prox);
}

}  // namespace

double orca_combined_radius(const Scene& scene, int i, int j) {
  // Summed in this order so that orca_agent_velocity's hoisted sum is bit-identical.
  return scene.agents[i].radius + 2.0 * scene.config.safety_margin + scene.agents[j].radius +
         personal_space(scene, i, j);
}

double orca_time_horizon(const Scene& scene, int i, int j) {
  return i != 0 && j == 0 ? scene.config.human_robot_horizon : scene.config.time_horizon;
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
  size_t used = 0;
  for (size_t k = 0; k < count; ++k) {
    const int j = scratch.neighbor_ids[k];
    if (!agent_present(scene, world.step, j)) continue;  // a recorded person not (yet) there
    if (j == 0 && (agent.policy == HumanPolicy::kOrcaUnaware ||
                   agent.policy == HumanPolicy::kReplayUnaware)) {
      continue;
    }
    scratch.neighbors[used++] = {world.pos[j], world.vel[j],
                                 base + scene.agents[j].radius + personal_space(scene, i, j),
                                 orca_time_horizon(scene, i, j)};
  }
  scratch.neighbors.resize(used);
  OrcaAgent self;
  self.pos = world.pos[i];
  self.vel = world.vel[i];
  self.pref_vel = preferred_velocity(scene, world, i);
  self.max_speed = agent.v_pref;
  self.cooperation = i == 0 ? cfg.robot_cooperation : agent.cooperation;
  return orca_velocity(self, scratch.neighbors.data(), scratch.neighbors.size(), cfg.dt,
                       scratch.orca);
}

namespace {

// A human's velocity for the coming step. A recorded person moves only while it is in the scene
// now and at the next step; `replay` moves it onto its track's next point exactly.
Vec2 human_velocity(const Scene& scene, const World& world, int i, const NeighborGrid* grid,
                    AgentScratch& scratch) {
  const HumanPolicy policy = scene.agents[i].policy;
  if (policy == HumanPolicy::kStatic) return {};
  if (is_recorded(scene, i)) {
    if (!agent_present(scene, world.step, i) || !agent_present(scene, world.step + 1, i)) {
      return {};
    }
    if (policy == HumanPolicy::kReplay) {
      const Track& t = scene.tracks[i];
      return (t.pos[world.step + 1 - t.first_step] - world.pos[i]) * (1.0 / scene.config.dt);
    }
  }
  return orca_agent_velocity(scene, world, i, grid, scratch);
}

}  // namespace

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
      ws.new_vel[i] = human_velocity(scene, world, i, grid ? &ws.grid : nullptr, scratch);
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
  const bool returns = scene.config.human_at_goal == HumanAtGoal::kReturn;
  const double tolerance = scene.config.goal_tolerance;
  for (int i = 0; i < n; ++i) {
    world.vel[i] = ws.new_vel[i];
    world.pos[i] += ws.new_vel[i] * dt;
    world.path_length[i] += norm(ws.new_vel[i]) * dt;
    if (is_recorded(scene, i)) {
      // On its track exactly (pos + v dt can be an ulp off), and no goal to reach.
      const Track& t = scene.tracks[i];
      if (scene.agents[i].policy == HumanPolicy::kReplay && agent_present(scene, world.step, i) &&
          agent_present(scene, world.step - 1, i)) {
        world.pos[i] = t.pos[world.step - t.first_step];
      }
      continue;
    }
    if (returns && i != 0) {
      // A returning human turns round at each end of its walk; the first arrival is its goal's.
      if (norm(world.pos[i] - current_target(scene, world, i)) > tolerance) continue;
      world.legs[i] += 1;
    } else if (world.at_goal[i] || norm(world.pos[i] - scene.agents[i].goal) > tolerance) {
      continue;
    }
    if (!world.at_goal[i]) {
      world.at_goal[i] = 1;
      world.arrival_time[i] = world.time;
    }
  }
}

}  // namespace sinav
