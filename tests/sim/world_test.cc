// The world's state and configuration (src/sim/world.cc): the initial state, the hash every
// determinism test relies on, the time limit of SPEC §4 and SimConfig's own checks.
#include "sinav/sim/world.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "fixtures.h"

namespace sinav {
namespace {

TEST(World, InitialStateIsTheStartsAtRest) {
  AgentParams robot = test::agent({1, 2}, {5, 2});
  robot.start_heading = 0.4;
  const Scene s = test::scene_of({robot, test::agent({3, 3}, {-3, 3})});
  const World w = initial_world(s);
  ASSERT_EQ(w.num_agents(), 2);
  EXPECT_EQ(w.pos[1], Vec2(3, 3));
  EXPECT_EQ(w.vel[0], Vec2());
  EXPECT_EQ(w.robot_heading, 0.4);
  EXPECT_EQ(w.arrival_time[1], -1.0);
  EXPECT_EQ(w.time, 0.0);
}

TEST(World, HashSeesEveryStateField) {
  const Scene s = test::scene_of({test::agent({0, 0}, {5, 0}), test::agent({3, 3}, {-3, 3})});
  const World w = initial_world(s);
  const uint64_t h = hash_world(w);
  EXPECT_EQ(hash_world(initial_world(s)), h);
  World c = w;
  c.pos[1].y = std::nextafter(3.0, 4.0);  // one ulp
  EXPECT_NE(hash_world(c), h);
  c = w;
  c.at_goal[0] = 1;
  EXPECT_NE(hash_world(c), h);
  c = w;
  c.legs[1] = 1;
  EXPECT_NE(hash_world(c), h);
  c = w;
  c.robot_heading = 1e-300;
  EXPECT_NE(hash_world(c), h);
}

TEST(SimConfig, TimeLimitFollowsTheSpecAndIsCapped) {
  SimConfig cfg;
  const AgentParams a = test::agent({0, 0}, {8, 0}, 2.0);  // 4 s at v_pref
  EXPECT_DOUBLE_EQ(agent_time_limit(cfg, a), cfg.time_limit_ratio * 4.0 + cfg.time_limit_extra);
  const AgentParams far = test::agent({0, 0}, {1e5, 0}, 1e-3);
  EXPECT_DOUBLE_EQ(agent_time_limit(cfg, far), kMaxEpisodeSteps * cfg.dt);
  cfg.time_limit_ratio = 0.0;
  cfg.time_limit_extra = 0.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  EXPECT_EQ(kinematics_names().size(), 2u);
}

}  // namespace
}  // namespace sinav
