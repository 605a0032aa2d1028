// Every built-in scenario draws valid scenes, deterministically per seed, within the SPEC's
// time limits.
#include "sinav/env/scenario.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <variant>

#include "fixtures.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

using test::same_scene;

class BuiltInScenario : public ::testing::TestWithParam<std::string> {};

bool is_circle(const std::string& n) { return n.rfind("circle_crossing", 0) == 0; }
bool is_passing(const std::string& n) { return n.rfind("passing", 0) == 0; }
bool is_standing(const std::string& n) { return n.rfind("standing", 0) == 0; }
bool is_fixed(const std::string& n) { return is_passing(n) || is_standing(n); }
bool is_pair(const std::string& n) { return is_fixed(n) || n == "pedestrian_zone"; }

TEST_P(BuiltInScenario, DrawsValidScenes) {
  const std::string name = GetParam();
  const ScenarioSpec spec = named_scenario(name);
  const int humans = scenario_num_humans(spec);
  EXPECT_EQ(humans, is_pair(name) ? 2 : 7);
  int homogeneous_scenes = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Scene s = make_scene(spec, seed);
    ASSERT_EQ(s.num_humans(), humans);
    EXPECT_NO_THROW(s.config.validate());
    EXPECT_NEAR(s.time_limit, agent_time_limit(s.config, s.agents[0]), 1e-12);
    const AgentParams& robot = s.agents[0];
    EXPECT_EQ(robot.r_prox, 0.0);
    EXPECT_EQ(robot.v_pref, 1.0);
    EXPECT_EQ(robot.radius, 0.3);
    // Starts (and goals) at least 1 m apart.
    for (int i = 0; i < s.num_agents(); ++i) {
      for (int j = i + 1; j < s.num_agents(); ++j) {
        EXPECT_GE(norm(s.agents[i].start - s.agents[j].start), 1.0 - 1e-12) << name << seed;
        EXPECT_GE(norm(s.agents[i].goal - s.agents[j].goal), 1.0 - 1e-12) << name << seed;
      }
    }
    bool all_same_r_prox = true;
    for (int i = 1; i < s.num_agents(); ++i) {
      const AgentParams& h = s.agents[i];
      EXPECT_EQ(h.radius, 0.3);
      EXPECT_EQ(h.policy, HumanPolicy::kOrca);
      all_same_r_prox = all_same_r_prox && h.r_prox == s.agents[1].r_prox;
      if (is_fixed(name)) continue;
      EXPECT_GE(h.cooperation, 0.3);
      EXPECT_LE(h.cooperation, 0.7);
      EXPECT_GE(h.r_prox, 0.0);
      EXPECT_LE(h.r_prox, 0.8);
      if (name == "pedestrian_zone") continue;  // its speeds: its own test below
      EXPECT_GE(h.v_pref, 0.5);
      EXPECT_LE(h.v_pref, 1.0);
    }
    if (all_same_r_prox) ++homogeneous_scenes;
    for (int i = 0; i < s.num_agents(); ++i) {
      const AgentParams& a = s.agents[i];
      if (is_circle(name)) {
        // Start and goal on the 4 m circle (uniform goals, the default), at least 4 m apart.
        EXPECT_NEAR(norm(a.start), 4.0, 1e-9);
        EXPECT_NEAR(norm(a.goal), 4.0, 1e-9);
        EXPECT_GE(norm(a.goal - a.start), 4.0 - 1e-12);
      } else if (name == "square_crossing" && i > 0) {
        // Start and goal on opposite halves (x) of the 10 m square.
        EXPECT_LE(std::fabs(a.start.x), 5.0);
        EXPECT_LE(std::fabs(a.start.y), 5.0);
        EXPECT_LE(std::fabs(a.goal.x), 5.0);
        EXPECT_LE(std::fabs(a.goal.y), 5.0);
        EXPECT_LE(a.start.x * a.goal.x, 0.0);
      }
    }
    if (is_passing(name)) {
      EXPECT_EQ(robot.start, Vec2(-5, 0));
      EXPECT_EQ(robot.goal, Vec2(5, 0));
      for (int i = 1; i <= 2; ++i) {
        const AgentParams& h = s.agents[i];
        EXPECT_EQ(h.r_prox, name == "passing_prox" ? 0.8 : 0.0);
        EXPECT_LT(h.goal.x, h.start.x);        // walking the other way
        EXPECT_GT(std::fabs(h.start.y), 0.0);  // off the axis
        EXPECT_LT(std::fabs(h.start.y), 0.6);  // but in the robot's way
        EXPECT_EQ(h.start.y, h.goal.y);        // parallel to it
      }
      EXPECT_GT(s.agents[2].start.x, s.agents[1].start.x);  // one after the other
    }
    if (is_standing(name)) {
      EXPECT_EQ(robot.start, Vec2(-5, 0));
      EXPECT_EQ(robot.goal, Vec2(5, 0));
      for (int i = 1; i <= 2; ++i) {
        const AgentParams& h = s.agents[i];
        EXPECT_EQ(h.r_prox, name == "standing_prox" ? 0.8 : 0.0);
        EXPECT_EQ(h.start, h.goal);  // standing
        EXPECT_LE(h.v_pref, 0.1);    // barely moving
        EXPECT_EQ(h.start.x, 0.0);   // across the robot's path
      }
      // The robot's axis runs through the first person's disc.
      EXPECT_LT(std::fabs(s.agents[1].start.y), s.agents[1].radius + robot.radius);
    }
  }
  if (name == "circle_crossing_ho") {
    EXPECT_EQ(homogeneous_scenes, 200);
  }
  if (name == "circle_crossing_he") {
    EXPECT_EQ(homogeneous_scenes, 0);
  }
  if (name == "circle_crossing") {  // HO or HE with probability 1/2
    EXPECT_GT(homogeneous_scenes, 70);
    EXPECT_LT(homogeneous_scenes, 130);
  }
}

TEST(PedestrianZone, DrawsWalkingAndStandingPairsOfHoAndHeSpaces) {
  const ScenarioSpec spec = named_scenario("pedestrian_zone");
  int standing = 0, homogeneous = 0;
  const int n = 400;
  for (uint64_t seed = 0; seed < n; ++seed) {
    const Scene s = make_scene(spec, seed);
    EXPECT_EQ(s.agents[0].start, Vec2(-5, 0));
    EXPECT_EQ(s.agents[0].goal, Vec2(5, 0));
    const AgentParams &a = s.agents[1], &b = s.agents[2];
    const bool stands = a.start == a.goal;
    EXPECT_EQ(stands, b.start == b.goal) << seed;  // a pair does the same
    if (stands) {
      ++standing;
      EXPECT_EQ(a.v_pref, 0.1);
      EXPECT_LE(std::fabs(a.start.x), 1.5);
      EXPECT_LE(std::fabs(a.start.y), 1.2);
      EXPECT_LE(norm(b.start - a.start), 1.6 + 1e-12);  // near each other (>= 1 m: above)
    } else {
      for (const AgentParams* h : {&a, &b}) {
        EXPECT_GE(h->v_pref, 0.5);
        EXPECT_LE(std::fabs(h->start.y), 0.5);  // in the robot's way
        EXPECT_EQ(h->goal, h->start - Vec2(10, 0));  // walking toward it
      }
      EXPECT_GE(b.start.x - a.start.x, 1.5);  // one after the other
    }
    homogeneous += a.r_prox == b.r_prox;
  }
  EXPECT_GT(standing, n / 2 - 40);
  EXPECT_LT(standing, n / 2 + 40);
  EXPECT_GT(homogeneous, n / 2 - 40);
  EXPECT_LT(homogeneous, n / 2 + 40);
  EXPECT_THROW(resolve_scenario("pedestrian_zone", 3), std::invalid_argument);
}

TEST(CircleCrossing, AntipodalGoalsAreTheAntipodePlusNoise) {
  ScenarioSpec spec = named_scenario("circle_crossing");
  std::get<CircleCrossing>(spec.kind).goals = CircleGoals::kAntipodal;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    const Scene s = make_scene(spec, seed);
    for (const AgentParams& a : s.agents) {
      EXPECT_NEAR(norm(a.start), 4.0, 1e-9);
      EXPECT_LE(std::fabs(a.goal.x + a.start.x), 0.5 + 1e-12);
      EXPECT_LE(std::fabs(a.goal.y + a.start.y), 0.5 + 1e-12);
    }
  }
}

TEST(CircleCrossing, UniformGoalsKeepTheMinimumDistanceAndSpread) {
  ScenarioSpec spec = named_scenario("circle_crossing");
  auto& cc = std::get<CircleCrossing>(spec.kind);
  cc.min_goal_distance = 6.5;
  double shortest = 1e9, longest = 0.0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    for (const AgentParams& a : make_scene(spec, seed).agents) {
      const double d = norm(a.goal - a.start);
      EXPECT_NEAR(norm(a.goal), 4.0, 1e-9);
      shortest = std::min(shortest, d);
      longest = std::max(longest, d);
    }
  }
  EXPECT_GE(shortest, 6.5 - 1e-12);
  EXPECT_GT(longest, 7.9);  // up to the diameter
  cc.min_goal_distance = 8.5;  // longer than the diameter
  EXPECT_THROW(make_scene(spec, 0), std::invalid_argument);
}

TEST_P(BuiltInScenario, SeedFixesTheScene) {
  const ScenarioSpec spec = named_scenario(GetParam());
  EXPECT_TRUE(same_scene(make_scene(spec, 42), make_scene(spec, 42)));
  if (is_fixed(GetParam())) {
    EXPECT_TRUE(same_scene(make_scene(spec, 1), make_scene(spec, 2)));  // deterministic layout
  } else {
    EXPECT_FALSE(same_scene(make_scene(spec, 1), make_scene(spec, 2)));
  }
}

INSTANTIATE_TEST_SUITE_P(All, BuiltInScenario, ::testing::ValuesIn(built_in_scenario_names()));

TEST(Scenario, CircleCrossingScalesTo200Humans) {
  for (int n : {1, 20, 50, 200}) {
    const ScenarioSpec spec = resolve_scenario("circle_crossing_he", n);
    for (uint64_t seed = 0; seed < 20; ++seed) {
      const Scene s = make_scene(spec, seed);
      ASSERT_EQ(s.num_humans(), n);
      for (int i = 0; i < s.num_agents(); ++i) {
        for (int j = i + 1; j < s.num_agents(); ++j) {
          ASSERT_GE(norm(s.agents[i].start - s.agents[j].start), 1.0 - 1e-12);
        }
      }
    }
  }
}

TEST(Scenario, TimeLimitFollowsTheSpec) {
  AgentParams r;
  r.start = {-4, 0};
  r.goal = {4, 0};
  r.v_pref = 1.0;
  EXPECT_DOUBLE_EQ(agent_time_limit(SimConfig{}, r), 26.0);
}

}  // namespace
}  // namespace sinav
