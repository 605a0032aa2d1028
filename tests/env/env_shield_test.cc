// The safety shield inside the env (env.shield, for training with it in the loop): a vetoed
// action is replaced before the robot moves, and each vetoed step's reward loses
// env.shield_penalty; without env.shield the env is what it was.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fixtures.h"
#include "sinav/env/env.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

struct Episode {
  EpisodeEnd end = EpisodeEnd::kRunning;
  double total_reward = 0.0;
  std::vector<Vec2> robot;  // after every step
};

// The robot drives straight at its goal (the `straight` robot's action) while a person walks
// head-on at it.
Episode straight_into_walker(bool shield, double penalty) {
  EnvConfig config;
  config.shield = shield;
  config.shield_penalty = penalty;
  Env env(config);
  std::vector<float> obs(env.obs_size()), mask(env.max_humans());
  env.reset_scene(test::head_on_walker(Kinematics::kUnicycle), obs.data(), mask.data());
  Episode e;
  while (!env.done()) {
    const Vec2 to_goal = env.scene().agents[0].goal - env.world().pos[0];
    const Vec2 a = action_toward(env.scene(), env.world(), to_goal * (1.0 / norm(to_goal)));
    const float action[2] = {static_cast<float>(a.x), static_cast<float>(a.y)};
    e.total_reward += env.step(action, obs.data(), mask.data()).reward;
    e.robot.push_back(env.world().pos[0]);
  }
  e.end = env.info().end;
  return e;
}

TEST(EnvShield, ReplacesAVetoedActionBeforeTheRobotMoves) {
  EXPECT_EQ(straight_into_walker(false, 0.0).end, EpisodeEnd::kCollision);
  const Episode shielded = straight_into_walker(true, 0.0);
  EXPECT_EQ(shielded.end, EpisodeEnd::kSuccess);
  double farthest_aside = 0.0;  // the walker comes along y = 0: the shield steps off it
  for (const Vec2& p : shielded.robot) farthest_aside = std::max(farthest_aside, std::abs(p.y));
  EXPECT_GT(farthest_aside, 0.3);
}

TEST(EnvShield, EachVetoedStepPaysThePenalty) {
  const Episode free = straight_into_walker(true, 0.0);
  const Episode paying = straight_into_walker(true, 0.5);
  ASSERT_EQ(free.robot.size(), paying.robot.size());  // the penalty does not change the motion
  for (size_t k = 0; k < free.robot.size(); ++k) {
    EXPECT_EQ(free.robot[k].x, paying.robot[k].x);
    EXPECT_EQ(free.robot[k].y, paying.robot[k].y);
  }
  const double paid = free.total_reward - paying.total_reward;
  EXPECT_GT(paid, 0.5 - 1e-9);
  const double steps = paid / 0.5;
  EXPECT_NEAR(steps, std::round(steps), 1e-9) << "the penalty comes in whole vetoed steps";
}

TEST(EnvShield, ThePenaltyIsCheckedByItsKey) {
  EnvConfig config;
  config.shield_penalty = -1.0;
  try {
    config.validate();
    FAIL() << "a negative penalty must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("env.shield_penalty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinav
