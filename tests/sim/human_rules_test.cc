// The world's open choices (SPEC §2, docs/calibration.md) as properties: how much personal space
// a human keeps from the robot and with which horizon, the human-human rule, a human that walks
// back from its goal, and the time limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

using test::agent;

// Smallest centre distance of a and b while both move linearly within one step.
double min_distance_during_step(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 p = b0 - a0, d = (b1 - a1) - (b0 - a0);
  const double dd = abs_sq(d);
  const double s = dd > 0.0 ? std::clamp(-dot(p, d) / dd, 0.0, 1.0) : 0.0;
  return norm(p + s * d);
}

// A robot that drives straight along the x axis at 1 m/s (it avoids nobody) and one human coming
// the other way 5 cm off the axis; returns the smallest surface distance during the pass and
// (first_reaction) the first step at which the human leaves its preferred velocity.
double pass_straight_robot(double r_prox, double cooperation, SimConfig cfg,
                           int* first_reaction = nullptr) {
  const Scene s = test::scene_of(
      {agent({-4, 0}, {4, 0}), agent({4, 0.05}, {-4, 0.05}, 1.0, cooperation, r_prox)}, cfg);
  World w = initial_world(s);
  SimWorkspace ws;
  double min_surface = 1e9;
  if (first_reaction != nullptr) *first_reaction = -1;
  for (int k = 0; k < 60; ++k) {
    RobotMotion m;
    m.velocity = {1.0, 0.0};
    const World old = w;
    const Vec2 preferred = preferred_velocity(s, old, 1);
    step_world(s, w, m, ws);
    min_surface = std::min(
        min_surface, min_distance_during_step(old.pos[0], w.pos[0], old.pos[1], w.pos[1]) - 0.6);
    if (first_reaction != nullptr && *first_reaction < 0 && norm(w.vel[1] - preferred) > 1e-9) {
      *first_reaction = k;
    }
  }
  return min_surface;
}

// Measured: with c = 1 the human slides along the velocity obstacle's leg and keeps exactly the
// distance it plans with (as in sim_test.cc's HumansKeepTheLargerPersonalSpace).
constexpr double kPassTolerance = 1e-6;  // m

TEST(HumanRobotSpace, HumanKeepsItsShareOfItsSpaceFromTheRobot) {
  const double margin = 2 * SimConfig{}.safety_margin;
  for (double share : {0.0, 0.5, 1.0}) {
    for (double r_prox : {0.3, 0.8}) {
      SimConfig cfg;
      cfg.human_robot_space = share;
      const double d = pass_straight_robot(r_prox, 1.0, cfg);
      EXPECT_NEAR(d, share * r_prox + margin, kPassTolerance) << share << " x " << r_prox;
      EXPECT_GT(d, 0.0);  // never overlaps a robot it can avoid
    }
  }
}

TEST(HumanRobotSpace, CollisionOnlyHumanPassesTheRobotInsideItsSpaceButKeepsItFromHumans) {
  SimConfig cfg;
  cfg.human_robot_space = 0.0;
  // Against the robot: closer than its personal space of 0.8 m, but no overlap.
  const double d = pass_straight_robot(0.8, 0.5, cfg);
  EXPECT_LT(d, 0.8);
  EXPECT_GT(d, 0.0);
  // Against another human it still keeps the larger space.
  Scene s = test::two_agents_head_on(0.5, 0.5, 0.8, 0.2);
  s.config = cfg;
  World w = initial_world(s);
  SimWorkspace ws;
  double min_surface = 1e9;
  for (int k = 0; k < 150; ++k) {
    test::step_humans(s, w, ws);
    min_surface = std::min(min_surface, surface_distance(s, w, 1, 2));
  }
  EXPECT_GT(min_surface, 0.8);
}

TEST(HumanRobotSpace, AShorterHorizonAgainstTheRobotReactsLater) {
  // Head on at 2 m/s closing speed from 8 m: with a 1 s horizon the human leaves its preferred
  // velocity later than with the 5 s one, and still passes without overlap.
  SimConfig late;
  late.human_robot_horizon = 1.0;
  int react_late = -1, react_early = -1;
  const double near = pass_straight_robot(0.8, 0.5, late, &react_late);
  pass_straight_robot(0.8, 0.5, SimConfig{}, &react_early);
  EXPECT_GE(react_early, 0);
  EXPECT_GT(react_late, react_early + 5);
  EXPECT_GT(near, 0.0);
  EXPECT_EQ(orca_time_horizon(test::scene_of({agent({0, 0}, {1, 0}), agent({2, 0}, {0, 0})}, late), 1, 0),
            1.0);
}

// Two humans head on with personal spaces p1, p2 under a human-human rule.
double head_on(HumanHumanSpace rule, double p1, double p2) {
  Scene s = test::two_agents_head_on(0.5, 0.5, p1, p2);
  s.config.human_human_space = rule;
  World w = initial_world(s);
  SimWorkspace ws;
  double min_surface = 1e9;
  for (int k = 0; k < 150; ++k) {
    test::step_humans(s, w, ws);
    min_surface = std::min(min_surface, surface_distance(s, w, 1, 2));
  }
  return min_surface;
}

TEST(HumanHumanSpace, RulesKeepOwnLargerOrSummedSpaces) {
  const double margin = 2 * SimConfig{}.safety_margin;
  // Equal spaces: own = max = p, sum = 2 p (sampled at the ends of steps: up to ~2 cm more).
  EXPECT_NEAR(head_on(HumanHumanSpace::kOwn, 0.3, 0.3), 0.3 + margin, 0.03);
  EXPECT_NEAR(head_on(HumanHumanSpace::kMax, 0.3, 0.3), 0.3 + margin, 0.03);
  EXPECT_NEAR(head_on(HumanHumanSpace::kSum, 0.3, 0.3), 0.6 + margin, 0.03);
  // Unequal: max keeps the larger, sum both, own something in between (each plans its own).
  const double own = head_on(HumanHumanSpace::kOwn, 0.2, 0.5);
  const double max = head_on(HumanHumanSpace::kMax, 0.2, 0.5);
  const double sum = head_on(HumanHumanSpace::kSum, 0.2, 0.5);
  EXPECT_NEAR(max, 0.5 + margin, 0.03);
  EXPECT_NEAR(sum, 0.7 + margin, 0.03);
  EXPECT_GT(own, 0.2);
  EXPECT_LT(own, max);
  const Scene s = test::two_agents_head_on(0.5, 0.5, 0.2, 0.5);
  for (HumanHumanSpace rule : {HumanHumanSpace::kOwn, HumanHumanSpace::kMax, HumanHumanSpace::kSum}) {
    Scene r = s;
    r.config.human_human_space = rule;
    const double expected = rule == HumanHumanSpace::kOwn ? 0.2 : rule == HumanHumanSpace::kMax ? 0.5 : 0.7;
    EXPECT_NEAR(orca_combined_radius(r, 1, 2), 0.6 + 2 * r.config.safety_margin + expected, 1e-12);
  }
}

TEST(HumanAtGoal, ReturningHumanWalksBackAndItsArrivalIsTheFirst) {
  // 3.1 m at 0.7 m/s: the goal after 21 steps (sim_test.cc), then back to the start.
  SimConfig cfg;
  cfg.human_at_goal = HumanAtGoal::kReturn;
  const Scene s = test::humans_only({agent({0, 0}, {3.1, 0}, 0.7)}, cfg);
  World w = initial_world(s);
  SimWorkspace ws;
  int first = -1;
  for (int k = 1; k <= 200 && w.legs[1] < 2; ++k) {
    test::step_humans(s, w, ws);
    if (first < 0 && w.at_goal[1]) first = k;
  }
  EXPECT_EQ(first, 21);
  EXPECT_NEAR(w.arrival_time[1], 21 * 0.2, 1e-9);  // kept from the first arrival
  EXPECT_EQ(w.legs[1], 2);                         // back at the start
  EXPECT_LT(norm(w.pos[1] - s.agents[1].start), s.config.goal_tolerance + 1e-9);
  EXPECT_EQ(current_target(s, w, 1), s.agents[1].goal);  // heading out again
  // Under the stop rule it stays at its goal.
  SimConfig stays;
  stays.human_at_goal = HumanAtGoal::kStop;
  const Scene stop = test::humans_only({agent({0, 0}, {3.1, 0}, 0.7)}, stays);
  World v = initial_world(stop);
  for (int k = 0; k < 60; ++k) test::step_humans(stop, v, ws);
  EXPECT_EQ(v.legs[1], 0);
  EXPECT_LT(norm(v.pos[1] - stop.agents[1].goal), stop.config.goal_tolerance);
}

TEST(TimeLimit, RatioAndExtraSetTheLimit) {
  AgentParams a = agent({0, 0}, {6, 8}, 0.5);  // 10 m at 0.5 m/s: 20 s straight
  SimConfig cfg;
  EXPECT_DOUBLE_EQ(agent_time_limit(cfg, a), 2 * 20.0 + 10.0);  // SPEC §4
  cfg.time_limit_ratio = 1.5;
  cfg.time_limit_extra = 0.0;
  EXPECT_DOUBLE_EQ(agent_time_limit(cfg, a), 30.0);
  cfg.time_limit_ratio = 0.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);  // no limit at all
}

}  // namespace
}  // namespace sinav
