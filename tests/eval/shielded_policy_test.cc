// The safety shield around a policy in evaluation (include/sinav/eval/shielded_policy.h,
// docs/recorded.md): it keeps the policy's action when nobody is predicted near, and among
// recorded people who never avoid the robot it vetoes the `straight` robot's way into them.
#include "sinav/eval/shielded_policy.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "fixtures.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/plan/planners.h"
#include "sinav/plan/safety_shield.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

EvalResult run(const std::string& scene, const RobotPolicy& policy, int episodes,
               uint64_t seed = 1000) {
  EvalOptions opt;
  opt.episodes = episodes;
  opt.seed = seed;
  return evaluate(eval_env_config(named_scenario(scene), policy), policy, opt);
}

TEST(Shield, VetoesTheWayIntoPeopleWhoDoNotAvoid) {
  const RobotPolicy straight = baseline_robot_policy(BaselinePolicy::kStraight);
  const RobotPolicy shielded = shielded_policy(straight);
  EXPECT_EQ(shielded.name, "straight+shield");
  const EvalResult bare = run("zara2", straight, 30);
  const EvalResult safe = run("zara2", shielded, 30);
  EXPECT_GE(bare.summary.collisions, 10);  // 73 of 100 with evaluation seed 1000
  EXPECT_LE(safe.summary.collisions * 3, bare.summary.collisions);
  EXPECT_GT(safe.summary.success, bare.summary.success);
}

// A policy that always asks for the same action: the shield passes it through while nobody is
// within reach, so the shielded and the bare episode are the same.
TEST(Shield, KeepsTheActionWhileNobodyIsNear) {
  RobotPolicy fixed;
  fixed.name = "fixed";
  fixed.act = [](const Env&, const float*, const float*, float* action) {
    action[0] = 0.3f;
    action[1] = -0.05f;
  };
  // One human, who all but stands at its start on a circle of 30 m.
  ScenarioSpec empty = named_scenario("circle_crossing");
  std::get<CircleCrossing>(empty.kind).num_humans = 1;
  std::get<CircleCrossing>(empty.kind).radius = 30.0;
  empty.humans.v_pref_min = empty.humans.v_pref_max = 1e-4;
  const RobotPolicy shielded = shielded_policy(fixed);
  EvalOptions opt;
  opt.episodes = 3;
  const EvalResult a = evaluate(eval_env_config(empty, fixed), fixed, opt);
  const EvalResult b = evaluate(eval_env_config(empty, shielded), shielded, opt);
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(a.episodes[e].end, EpisodeEnd::kTimeout);  // it circles near its start
    EXPECT_GT(a.episodes[e].steps, 100);
    EXPECT_EQ(a.episodes[e].steps, b.episodes[e].steps);
    EXPECT_EQ(a.episodes[e].robot_path_length, b.episodes[e].robot_path_length);
  }
}

// A policy whose action lasts: `orca`, which slows and waits for people to give way (they do
// not, in `replay`). Tested for one step, its action passes while an escape exists after it, and
// a few steps later none is left; the 0.6 s test vetoes in time more often.
TEST(Shield, TestsThePolicysActionHeldForAWhile) {
  const RobotPolicy orca = baseline_robot_policy(BaselinePolicy::kOrca);
  int one_step = 0, held = 0;
  for (const char* scene : {"eth", "univ"}) {
    one_step += run(scene, shielded_policy(orca, 0.2), 40, 7).summary.collisions;
    held += run(scene, shielded_policy(orca), 40, 7).summary.collisions;
  }
  EXPECT_LT(held, one_step) << "collisions with the 0.6 s test " << held << ", one step "
                            << one_step;
}

// The predictive robot's plan is holonomic; a unicycle cannot always follow its next move (a step
// sideways or back) clear of the people. When it cannot, the shield takes a fan action that stays
// clear longer: on eth with `straight`, every veto's replacement stays clear at least as long as
// the plan's move (by the shield's own measure), and some stay clear strictly longer.
TEST(Shield, TakesAMoveTheUnicycleCanFollowClear) {
  const RobotPolicy straight = baseline_robot_policy(BaselinePolicy::kStraight);
  int vetoes = 0, worse = 0, better = 0;
  RobotPolicy checked = straight;
  checked.act = [&](const Env& env, const float* obs, const float* mask, float* action) {
    straight.act(env, obs, mask, action);
    Vec2 replacement;
    if (!shield_veto(env.scene(), env.world(), {action[0], action[1]}, kShieldPolicyHoldSeconds,
                     &replacement)) {
      return;
    }
    ++vetoes;
    const Scene& scene = env.scene();
    const World& world = env.world();
    const RobotPlan plan = plan_predictive(scene, world);
    const Vec2 planned = action_toward(scene, world, plan_desired_velocity(plan, scene, world));
    const int taken = shield_clear_steps(scene, world, replacement, scene.config.dt);
    const int of_plan = shield_clear_steps(scene, world, planned, scene.config.dt);
    worse += taken < of_plan;
    better += taken > of_plan;
    action[0] = static_cast<float>(replacement.x);
    action[1] = static_cast<float>(replacement.y);
  };
  run("eth", checked, 20, 7);
  EXPECT_GT(vetoes, 100);
  EXPECT_EQ(worse, 0);
  EXPECT_GT(better, 0) << vetoes << " vetoes";
}

}  // namespace
}  // namespace sinav
