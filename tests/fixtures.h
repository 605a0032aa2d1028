// Test builders and tolerance helpers shared by the simulator tests (STYLE.md §11).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "sinav/base/math.h"
#include "sinav/base/rng.h"
#include "sinav/sim/events.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"
#include "sinav/sim/world.h"

namespace sinav::test {

// Sanitizer builds run 5-10x slower; crowd tests use smaller counts there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// An agent with the given start, goal and parameters (radius 0.3 m).
inline AgentParams agent(Vec2 start, Vec2 goal, double v_pref = 1.0, double c = 0.5,
                         double r_prox = 0.0) {
  AgentParams a;
  a.start = start;
  a.goal = goal;
  a.v_pref = v_pref;
  a.cooperation = c;
  a.r_prox = r_prox;
  const Vec2 d = goal - start;
  a.start_heading = std::atan2(d.y, d.x);
  return a;
}

// A scene from agents (agents[0] is the robot) with the default SimConfig.
inline Scene scene_of(std::vector<AgentParams> agents, SimConfig cfg = {}) {
  Scene s;
  s.name = "test";
  s.config = cfg;
  s.agents = std::move(agents);
  s.time_limit = 1e9;
  return s;
}

// A robot going from (0, 0) to (8, 0) and one recorded person walking at it along its line at
// 1.25 m/s from (10, 0) (the planning robots' and the shield's tests).
inline Scene head_on_walker(Kinematics kinematics) {
  Scene scene;
  scene.config.kinematics = kinematics;
  AgentParams robot;
  robot.goal = {8.0, 0.0};
  robot.v_pref = 1.0;
  scene.agents.push_back(robot);
  AgentParams walker;
  walker.policy = HumanPolicy::kReplay;
  Track t;
  for (int k = 0; k <= 60; ++k) t.pos.push_back({10.0 - 0.25 * k, 0.0});
  walker.start = walker.goal = t.pos.front();
  scene.agents.push_back(walker);
  scene.tracks = {Track{}, t};
  scene.time_limit = 2.0 * 8.0 + 10.0;
  return scene;
}

// A robot parked far away (so it influences nobody) followed by `humans`.
inline Scene humans_only(std::vector<AgentParams> humans, SimConfig cfg = {}) {
  std::vector<AgentParams> agents;
  agents.push_back(agent({1000.0, 1000.0}, {1000.0, 1000.0}));
  for (AgentParams& h : humans) agents.push_back(h);
  return scene_of(std::move(agents), cfg);
}

// Two humans walking at each other along the x axis, 8 m apart, with a small y offset so the
// symmetric deadlock of exact head-on ORCA is broken (offset 0 is the degenerate case).
inline Scene two_agents_head_on(double c1 = 0.5, double c2 = 0.5, double r_prox1 = 0.0,
                                double r_prox2 = 0.0, double y_offset = 0.05) {
  return humans_only({agent({-4.0, 0.0}, {4.0, 0.0}, 1.0, c1, r_prox1),
                      agent({4.0, y_offset}, {-4.0, y_offset}, 1.0, c2, r_prox2)});
}

// n humans on a circle of `radius`, heading for the antipode; angles are jittered by `jitter`
// rad from `rng` when it is given (an exactly symmetric circle deadlocks, SPEC §2). The robot is
// parked far away.
inline Scene circle(int n, double radius = 4.0, Rng* rng = nullptr, double jitter = 0.05) {
  std::vector<AgentParams> humans;
  for (int k = 0; k < n; ++k) {
    double a = 2.0 * kPi * k / n;
    double v = 1.0;
    if (rng != nullptr) {
      a += rng->uniform(-jitter, jitter);
      v = rng->uniform(0.9, 1.0);
    }
    const Vec2 p{radius * std::cos(a), radius * std::sin(a)};
    humans.push_back(agent(p, -p, v));
  }
  return humans_only(std::move(humans));
}

// Steps with the robot standing still at its start.
inline void step_humans(const Scene& scene, World& w, SimWorkspace& ws,
                        ThreadPool* pool = nullptr) {
  RobotMotion still;
  still.heading = w.robot_heading;
  step_world(scene, w, still, ws, pool);
}

// Smallest human-human surface distance in the world (inf with fewer than two humans).
inline double min_human_surface(const Scene& s, const World& w) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < w.num_agents(); ++i) {
    for (int j = i + 1; j < w.num_agents(); ++j) {
      best = std::min(best, surface_distance(s, w, i, j));
    }
  }
  return best;
}

// A random world for property tests: n agents (robot included) in a square of side `side`, with
// random velocities, goals and parameters; positions may overlap (ORCA must cope).
inline void random_world(Rng& rng, int n, double side, Scene* scene, World* world) {
  std::vector<AgentParams> agents;
  for (int i = 0; i < n; ++i) {
    AgentParams a = agent({rng.uniform(0, side), rng.uniform(0, side)},
                          {rng.uniform(0, side), rng.uniform(0, side)}, rng.uniform(0.5, 1.0),
                          rng.uniform(0.0, 1.0), i == 0 ? 0.0 : rng.uniform(0.0, 0.8));
    agents.push_back(a);
  }
  *scene = scene_of(std::move(agents));
  *world = initial_world(*scene);
  for (int i = 0; i < n; ++i) {
    const double ang = rng.uniform(0.0, 2.0 * kPi);
    const double sp = rng.uniform(0.0, scene->agents[i].v_pref);
    world->vel[i] = {sp * std::cos(ang), sp * std::sin(ang)};
    world->at_goal[i] = rng.bernoulli(0.1) ? 1 : 0;
  }
}

// Two scenes with the same agents (starts, goals, speeds, cooperation, personal spaces, radii).
inline bool same_scene(const Scene& a, const Scene& b) {
  if (a.num_agents() != b.num_agents()) return false;
  for (int i = 0; i < a.num_agents(); ++i) {
    const AgentParams &p = a.agents[i], &q = b.agents[i];
    if (p.start != q.start || p.goal != q.goal || p.v_pref != q.v_pref ||
        p.cooperation != q.cooperation || p.r_prox != q.r_prox || p.radius != q.radius) {
      return false;
    }
  }
  return true;
}

}  // namespace sinav::test
