// Humans who do not see the robot (HumanPolicy::kOrcaUnaware, scenario.humans_distribution.
// unaware_share; docs/recorded.md): they walk through a standing robot's place but still avoid
// each other, and the share decides how many there are.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "sinav/env/scenario.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

using test::agent;
using test::scene_of;

// The human's smallest centre distance to the robot (standing at the origin) and to a second
// human standing 3 m further on its path.
std::pair<double, double> closest(HumanPolicy policy) {
  AgentParams walker = agent({-3.0, 0.05}, {6.0, 0.05});
  walker.policy = policy;
  AgentParams stander = agent({3.0, 0.0}, {3.0, 0.0});
  stander.policy = HumanPolicy::kStatic;
  Scene s = scene_of({agent({0.0, 0.0}, {0.0, 0.0}), walker, stander});
  World w = initial_world(s);
  SimWorkspace ws;
  ws.per_thread.resize(1);
  double to_robot = 1e9, to_human = 1e9;
  for (int k = 0; k < 60; ++k) {
    step_world(s, w, RobotMotion{}, ws);
    to_robot = std::min(to_robot, center_distance(w, 0, 1));
    to_human = std::min(to_human, center_distance(w, 1, 2));
  }
  return {to_robot, to_human};
}

TEST(UnawareHumans, IgnoreTheRobotButAvoidHumans) {
  const auto [aware_robot, aware_human] = closest(HumanPolicy::kOrca);
  const auto [unaware_robot, unaware_human] = closest(HumanPolicy::kOrcaUnaware);
  EXPECT_GT(aware_robot, 0.6) << "an ORCA human goes round the robot";
  EXPECT_LT(unaware_robot, 0.6) << "an unaware one walks into it";
  EXPECT_GT(aware_human, 0.6);
  EXPECT_GT(unaware_human, 0.6) << "but still goes round the other human";
}

TEST(UnawareHumans, TheShareDecidesHowMany) {
  ScenarioSpec spec = resolve_scenario("circle_crossing", 40);
  auto unaware = [&](double share) {
    spec.humans.unaware_share = share;
    int n = 0;
    for (uint64_t seed = 0; seed < 20; ++seed) {
      for (const AgentParams& a : make_scene(spec, seed).agents) {
        n += a.policy == HumanPolicy::kOrcaUnaware ? 1 : 0;
      }
    }
    return n;
  };
  EXPECT_EQ(unaware(0.0), 0);
  EXPECT_EQ(unaware(1.0), 800);
  const int half = unaware(0.5);
  EXPECT_GT(half, 330);
  EXPECT_LT(half, 470);
}

}  // namespace
}  // namespace sinav
