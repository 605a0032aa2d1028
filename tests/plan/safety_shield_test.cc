// The safety shield (include/sinav/plan/safety_shield.h, docs/recorded.md): it keeps an action
// that stays clear of the foreseen people and, vetoing one that does not, takes a way around.
// The shield around a policy in evaluation: tests/eval/shielded_policy_test.cc; in the env's
// loop: tests/env/env_test.cc.
#include "sinav/plan/safety_shield.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures.h"
#include "sinav/env/env.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

// One person walks head-on at the unicycle robot along its line at 1.25 m/s: `straight` is hit;
// with the shield, which vetoes and takes the predictive robot's way around, it arrives.
EpisodeEnd head_on_episode(bool shield) {
  const Scene scene = test::head_on_walker(Kinematics::kUnicycle);
  Env env(EnvConfig{});
  std::vector<float> obs(env.obs_size()), mask(env.max_humans());
  env.reset_scene(scene, obs.data(), mask.data());
  float action[2];
  while (!env.done()) {
    const Vec2 to_goal =
        action_toward(env.scene(), env.world(), preferred_velocity(env.scene(), env.world(), 0));
    Vec2 a = to_goal;
    if (shield) shield_veto(env.scene(), env.world(), to_goal, kShieldPolicyHoldSeconds, &a);
    action[0] = static_cast<float>(a.x);
    action[1] = static_cast<float>(a.y);
    env.step(action, obs.data(), mask.data());
  }
  return env.info().end;
}

TEST(Shield, StepsAsideForSomeoneWalkingAtTheRobot) {
  EXPECT_EQ(head_on_episode(false), EpisodeEnd::kCollision);
  EXPECT_EQ(head_on_episode(true), EpisodeEnd::kSuccess);
}

// Nobody near: no veto, whatever the action; the test's measure is the whole horizon.
TEST(Shield, DoesNotVetoWhenNobodyIsNear) {
  Scene scene = test::scene_of({test::agent({0, 0}, {10, 0}), test::agent({30, 30}, {30, 40})});
  const World world = initial_world(scene);
  for (const Vec2& a : escape_fan()) {
    Vec2 replacement{9.0, 9.0};
    int64_t work = 0;
    EXPECT_FALSE(shield_veto(scene, world, a, kShieldPolicyHoldSeconds, &replacement, &work));
    EXPECT_EQ(replacement, (Vec2{9.0, 9.0}));
    EXPECT_GT(work, 0);
    EXPECT_EQ(shield_clear_steps(scene, world, a, kShieldPolicyHoldSeconds),
              static_cast<int>(std::lround(kShieldTestHorizon / scene.config.dt)));
  }
}

}  // namespace
}  // namespace sinav
