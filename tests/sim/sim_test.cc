// The world step on analytic cases: a lone agent's arrival time, head-on passing, cooperation and
// personal space.
#include "sinav/sim/sim.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"

namespace sinav {
namespace {

using test::agent;
using test::humans_only;
using test::step_humans;

TEST(PreferredVelocity, PointsAtGoalAndDoesNotOvershoot) {
  SimConfig stop;
  stop.human_at_goal = HumanAtGoal::kStop;  // zero at the goal
  const Scene s = humans_only({agent({0, 0}, {3, 4}, 0.8)}, stop);
  World w = initial_world(s);
  auto pref_at = [&](Vec2 p, bool at_goal) {
    w.pos[1] = p;
    w.at_goal[1] = at_goal;
    return preferred_velocity(s, w, 1);
  };
  const Vec2 far = pref_at({0, 0}, false);
  EXPECT_NEAR(far.x, 0.8 * 0.6, 1e-12);
  EXPECT_NEAR(far.y, 0.8 * 0.8, 1e-12);
  // 0.1 m from the goal: the step covers exactly that distance (0.5 m/s for 0.2 s).
  const Vec2 near = pref_at({3, 3.9}, false);
  EXPECT_NEAR(near.x, 0.0, 1e-12);
  EXPECT_NEAR(near.y, 0.5, 1e-12);
  EXPECT_EQ(pref_at({1, 1}, true), Vec2());
  EXPECT_EQ(pref_at({3, 4}, false), Vec2());
}

// Steps until agent 1 is at its goal; returns the number of steps (or -1 after max_steps).
int steps_to_goal(const Scene& s, World& w, int max_steps = 1000) {
  SimWorkspace ws;
  for (int k = 1; k <= max_steps; ++k) {
    step_humans(s, w, ws);
    if (w.at_goal[1]) return k;
  }
  return -1;
}

TEST(StepWorld, LoneAgentArrivesInTheExpectedNumberOfSteps) {
  // 3.1 m at 0.7 m/s, dt 0.2: full steps of 0.14 m until within the goal tolerance 0.2 m,
  // i.e. ceil((3.1 - 0.2) / 0.14) = 21 steps; it then stops there (zero preferred velocity).
  SimConfig stop;
  stop.human_at_goal = HumanAtGoal::kStop;
  const Scene s = humans_only({agent({0, 0}, {3.1, 0}, 0.7)}, stop);
  World w = initial_world(s);
  const int expected = static_cast<int>(std::ceil((3.1 - 0.2) / (0.7 * 0.2)));
  ASSERT_EQ(expected, 21);
  EXPECT_EQ(steps_to_goal(s, w), expected);
  EXPECT_NEAR(w.pos[1].x, 21 * 0.14, 1e-9);
  EXPECT_NEAR(w.arrival_time[1], 21 * 0.2, 1e-9);
  EXPECT_NEAR(w.path_length[1], 21 * 0.14, 1e-9);
  SimWorkspace ws;
  const Vec2 parked = w.pos[1];
  for (int k = 0; k < 10; ++k) step_humans(s, w, ws);
  EXPECT_EQ(w.pos[1], parked);
  EXPECT_EQ(w.vel[1], Vec2());
}

TEST(StepWorld, LastStepIsShortenedToLandOnTheGoal) {
  // With a tiny goal tolerance the agent needs ceil(3.1 / 0.14) = 23 steps; the last one covers
  // only the remaining 0.02 m and ends on the goal instead of overshooting it.
  SimConfig cfg;
  cfg.goal_tolerance = 1e-9;
  const Scene s = humans_only({agent({0, 0}, {3.1, 0}, 0.7)}, cfg);
  World w = initial_world(s);
  EXPECT_EQ(steps_to_goal(s, w), 23);
  EXPECT_NEAR(w.pos[1].x, 3.1, 1e-9);
  EXPECT_NEAR(w.pos[1].y, 0.0, 1e-12);
  EXPECT_NEAR(w.vel[1].x, (3.1 - 22 * 0.14) / 0.2, 1e-9);
}

// Smallest centre distance between a and b while both move linearly from their old to their
// new positions (the closest approach can fall between two steps).
double min_distance_during_step(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 p = b0 - a0, d = (b1 - a1) - (b0 - a0);
  const double dd = abs_sq(d);
  const double s = dd > 0.0 ? std::clamp(-dot(p, d) / dd, 0.0, 1.0) : 0.0;
  return norm(p + s * d);
}

struct HeadOnResult {
  double min_surface = 1e9;  // m
  double max_abs_y[2] = {0, 0};
  bool straight0 = true;  // agent 1 moved exactly along its preferred velocity every step
  bool arrived = false;
};

HeadOnResult run_head_on(const Scene& s, int steps = 150) {
  World w = initial_world(s);
  SimWorkspace ws;
  HeadOnResult r;
  for (int k = 0; k < steps; ++k) {
    const Vec2 pref = preferred_velocity(s, w, 1);
    const World old = w;
    step_humans(s, w, ws);
    if (w.vel[1] != pref) r.straight0 = false;
    r.min_surface = std::min(r.min_surface,
                             min_distance_during_step(old.pos[1], w.pos[1], old.pos[2], w.pos[2]) -
                                 s.agents[1].radius - s.agents[2].radius);
    for (int h = 0; h < 2; ++h) {
      const double y0 = s.agents[h + 1].start.y;
      r.max_abs_y[h] = std::max(r.max_abs_y[h], std::fabs(w.pos[h + 1].y - y0));
    }
  }
  r.arrived = w.at_goal[1] && w.at_goal[2];
  return r;
}

TEST(StepWorld, HeadOnAgentsPassWithoutOverlap) {
  const HeadOnResult r = run_head_on(test::two_agents_head_on());
  EXPECT_GT(r.min_surface, 0.0);
  // ORCA keeps the combined radius it plans with (+ 2 x 0.01 m margin) within a few mm.
  EXPECT_GT(r.min_surface, 0.015);
  EXPECT_TRUE(r.arrived);
  // Reciprocal: both deviate, by about the same amount.
  EXPECT_GT(r.max_abs_y[0], 0.1);
  EXPECT_GT(r.max_abs_y[1], 0.1);
  EXPECT_NEAR(r.max_abs_y[0], r.max_abs_y[1], 0.1);
}

TEST(StepWorld, CooperationDecidesWhoYields) {
  // c = 0 goes straight (its velocity is its preferred velocity at every step); c = 1 takes the
  // whole avoidance: it alone deviates, enough that they do not collide.
  const HeadOnResult r = run_head_on(test::two_agents_head_on(0.0, 1.0));
  EXPECT_TRUE(r.straight0);
  EXPECT_EQ(r.max_abs_y[0], 0.0);
  EXPECT_GT(r.max_abs_y[1], 0.5);
  EXPECT_GT(r.min_surface, 0.0);
  EXPECT_TRUE(r.arrived);
  // Swapped roles.
  const HeadOnResult swapped = run_head_on(test::two_agents_head_on(1.0, 0.0));
  EXPECT_FALSE(swapped.straight0);
  EXPECT_GT(swapped.max_abs_y[0], 0.5);
  EXPECT_EQ(swapped.max_abs_y[1], 0.0);
  EXPECT_GT(swapped.min_surface, 0.0);
  // Half-and-half: each deviates less than the lone yielder did.
  const HeadOnResult half = run_head_on(test::two_agents_head_on(0.5, 0.5));
  EXPECT_LT(half.max_abs_y[0], r.max_abs_y[1]);
  EXPECT_LT(half.max_abs_y[1], r.max_abs_y[1]);
}

// Measured (this implementation, head-on with a 5 cm offset, c = 0.5 each, or a straight robot
// and a c = 1 human): the smallest surface distance during the pass (the exact minimum of the
// linear motion within each step) equals the planned one, max(r_prox_i, r_prox_j) + 2 x 0.01 m
// margin, to better than 1e-9 m: ORCA slides along the velocity obstacle's leg. Sampled only at
// the ends of steps it would read up to ~2 cm more.
constexpr double kPassTolerance = 1e-6;  // m

TEST(StepWorld, HumansKeepTheLargerPersonalSpace) {
  const double margin = 2 * SimConfig{}.safety_margin;
  for (auto [p1, p2] : {std::pair{0.5, 0.2}, {0.2, 0.5}, {0.0, 0.5}, {0.8, 0.0}, {0.3, 0.3}}) {
    const HeadOnResult r = run_head_on(test::two_agents_head_on(0.5, 0.5, p1, p2));
    EXPECT_NEAR(r.min_surface, std::max(p1, p2) + margin, kPassTolerance)
        << "r_prox " << p1 << ", " << p2;
    EXPECT_TRUE(r.arrived);
  }
  // Without personal space they pass at about the margin.
  const HeadOnResult none = run_head_on(test::two_agents_head_on(0.5, 0.5, 0.0, 0.0));
  EXPECT_NEAR(none.min_surface, margin, kPassTolerance);
}

TEST(StepWorld, HumanKeepsItsOwnPersonalSpaceFromTheRobot) {
  // The robot drives straight along the x axis at 1 m/s (it does not avoid); a human with c = 1
  // (it takes the whole avoidance) comes the other way 5 cm off the axis. It keeps its own
  // r_prox (+ the margins) from the robot.
  SimConfig whole;
  whole.human_robot_space = 1.0;  // its whole space (human_rules_test.cc covers the shares)
  for (double r_prox : {0.0, 0.3, 0.6}) {
    const Scene s = test::scene_of(
        {agent({-4, 0}, {4, 0}), agent({4, 0.05}, {-4, 0.05}, 1.0, 1.0, r_prox)}, whole);
    World w = initial_world(s);
    SimWorkspace ws;
    double min_surface = 1e9;
    for (int k = 0; k < 60; ++k) {
      RobotMotion m;
      m.velocity = {1.0, 0.0};
      const World old = w;
      step_world(s, w, m, ws);
      min_surface = std::min(
          min_surface, min_distance_during_step(old.pos[0], w.pos[0], old.pos[1], w.pos[1]) - 0.6);
    }
    const double margin = 2 * s.config.safety_margin;
    EXPECT_NEAR(min_surface, r_prox + margin, kPassTolerance) << "r_prox " << r_prox;
  }
}

TEST(StepWorld, OrcaCombinedRadiusFollowsTheSpec) {
  Scene s = test::scene_of({agent({0, 0}, {1, 0}), agent({2, 0}, {0, 0}, 1.0, 0.5, 0.4),
                            agent({4, 0}, {0, 0}, 1.0, 0.5, 0.7)});
  s.config.safety_margin = 0.01;
  s.config.human_robot_space = 0.5;
  EXPECT_NEAR(orca_combined_radius(s, 1, 2), 0.6 + 0.7 + 0.02, 1e-12);
  EXPECT_NEAR(orca_combined_radius(s, 2, 1), 0.6 + 0.7 + 0.02, 1e-12);
  EXPECT_NEAR(orca_combined_radius(s, 1, 0), 0.6 + 0.5 * 0.4 + 0.02, 1e-12);  // half its space
  EXPECT_NEAR(orca_combined_radius(s, 0, 1), 0.6 + 0.02, 1e-12);  // the robot has no space
}

TEST(StepWorld, StaticHumanStaysPutAndIsAvoided) {
  std::vector<AgentParams> humans = {agent({-4, 0.05}, {4, 0.05}), agent({0, 0}, {0, 0})};
  humans[1].policy = HumanPolicy::kStatic;
  const Scene s = humans_only(humans);
  World w = initial_world(s);
  SimWorkspace ws;
  double min_surface = 1e9;
  for (int k = 0; k < 80; ++k) {
    step_humans(s, w, ws);
    min_surface = std::min(min_surface, surface_distance(s, w, 1, 2));
  }
  EXPECT_EQ(w.pos[2], Vec2(0, 0));
  EXPECT_GT(min_surface, 0.0);
  EXPECT_TRUE(w.at_goal[1]);
}

TEST(StepWorld, TwoPhaseStepUsesTheOldState) {
  // Stepping agent velocities one by one in place would let agent 2 see agent 1's new velocity;
  // the two-phase step must give the same velocities as orca_agent_velocity on the old world.
  const Scene s = test::circle(6, 3.0);
  World w = initial_world(s);
  SimWorkspace ws;
  for (int k = 0; k < 5; ++k) step_humans(s, w, ws);
  const World before = w;
  AgentScratch scratch;
  std::vector<Vec2> expected;
  for (int i = 1; i < s.num_agents(); ++i) {
    expected.push_back(orca_agent_velocity(s, before, i, nullptr, scratch));
  }
  step_humans(s, w, ws);
  for (int i = 1; i < s.num_agents(); ++i) {
    EXPECT_EQ(w.vel[i], expected[i - 1]);
    EXPECT_EQ(w.pos[i], before.pos[i] + expected[i - 1] * s.config.dt);
  }
}

}  // namespace
}  // namespace sinav
