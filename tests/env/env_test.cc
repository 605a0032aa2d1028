#include "sinav/env/env.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fixtures.h"
#include "sinav/base/rng.h"
#include "sinav/env/vec_env.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

EnvConfig circle_config(int history = 15) {
  EnvConfig cfg;
  cfg.scenario = named_scenario("circle_crossing");
  cfg.observation.history = history;
  cfg.observation.max_humans = 7;
  return cfg;
}

// A deterministic pseudo-random policy so episodes contain all kinds of endings.
void random_action(Rng& rng, float* a) {
  a[0] = static_cast<float>(rng.uniform(-1.0, 1.0));
  a[1] = static_cast<float>(rng.uniform(-1.0, 1.0));
}

TEST(Env, SameSeedSameEpisode) {
  Env a(circle_config()), b(circle_config());
  std::vector<float> oa(a.obs_size()), ob(b.obs_size()), ma(7), mb(7);
  a.reset(42, oa.data(), ma.data());
  b.reset(42, ob.data(), mb.data());
  EXPECT_EQ(oa, ob);
  Rng ra(1), rb(1);
  for (int t = 0; t < 50 && !a.done(); ++t) {
    float act_a[2], act_b[2];
    random_action(ra, act_a);
    random_action(rb, act_b);
    const StepResult sa = a.step(act_a, oa.data(), ma.data());
    const StepResult sb = b.step(act_b, ob.data(), mb.data());
    EXPECT_EQ(sa.reward, sb.reward);
    EXPECT_EQ(oa, ob);
  }
  EXPECT_EQ(hash_world(a.world()), hash_world(b.world()));
}

TEST(Env, RewardTermsSumToTheRewardAndEpisodeEnds) {
  Env env(circle_config(0));
  std::vector<float> obs(env.obs_size()), mask(7);
  env.reset(7, obs.data(), mask.data());
  const float straight[2] = {1.0f, 0.0f};  // full speed along the initial heading (toward the goal)
  double ret = 0.0;
  int steps = 0;
  StepResult r;
  do {
    r = env.step(straight, obs.data(), mask.data());
    const RewardTerms& t = env.info().reward;
    EXPECT_NEAR(t.terminal + t.progress + t.social + t.velocity + t.proxemic, r.reward, 1e-12);
    ret += r.reward;
    ++steps;
  } while (!r.terminated && steps < 1000);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_NE(env.info().end, EpisodeEnd::kRunning);
  EXPECT_EQ(env.info().episode.steps, steps);
  EXPECT_NEAR(env.info().episode.ep_return, ret, 1e-9);
  EXPECT_THROW(env.step(straight, obs.data(), mask.data()), std::logic_error);
}

TEST(Env, RobotAloneDrivingStraightSucceedsWithTheGoalReward) {
  EnvConfig cfg = circle_config(0);
  Env env(cfg);
  Scene scene = test::scene_of({test::agent({0, 0}, {3, 0})});
  scene.time_limit = agent_time_limit(scene.config, scene.agents[0]);
  std::vector<float> obs(env.obs_size()), mask(7);
  env.reset_scene(scene, obs.data(), mask.data());
  for (float m : mask) EXPECT_EQ(m, 0.0f);  // no humans: all padding
  const float full[2] = {1.0f, 0.0f};
  StepResult r;
  int steps = 0;
  do {
    r = env.step(full, obs.data(), mask.data());
    ++steps;
  } while (!r.terminated);
  // 3 m at 1 m/s, 0.2 m per step, done within 0.2 m of the goal: 14 steps reach 2.8 m.
  EXPECT_EQ(steps, 14);
  EXPECT_EQ(env.info().end, EpisodeEnd::kSuccess);
  EXPECT_EQ(env.info().reward.terminal, 4.0);
  // 13 progress steps of 0.2 m at R_gd1 = 0.1 plus the goal reward; speed = v_pref (R_SA = 0).
  EXPECT_NEAR(env.info().episode.ep_return, 13 * 0.02 + 4.0, 1e-9);
}

// A robot driving straight past a standing human whose space it crosses: the ledger counts the
// human-steps inside (every step with surface < r_prox) and the one entry, and the two
// payments of R_prox differ by exactly the steps after the entry.
TEST(Env, BothViolationCountsAndBothPaymentsOnAHandBuiltScene) {
  // Robot (0, 0) -> (8, 0) at 1 m/s (0.2 m per step); human standing at (3, 0.9), r_prox 0.8:
  // surface < 0.8 while |x - 3| < sqrt(1.4^2 - 0.9^2) = 1.072 m, i.e. x = 2.0, 2.2, ..., 4.0.
  Scene scene = test::scene_of({test::agent({0, 0}, {8, 0}), test::agent({3, 0.9}, {3, 0.9})});
  scene.agents[1].r_prox = 0.8;
  scene.agents[1].policy = HumanPolicy::kStatic;
  scene.time_limit = agent_time_limit(scene.config, scene.agents[0]);
  double social_sum[2] = {0.0, 0.0};
  EpisodeLedger ledger[2];
  for (int payment = 0; payment < 2; ++payment) {
    EnvConfig cfg = circle_config(0);
    cfg.reward.proxemic_payment = static_cast<ProxemicPayment>(payment);
    Env env(cfg);
    std::vector<float> obs(env.obs_size()), mask(7);
    env.reset_scene(scene, obs.data(), mask.data());
    const float full[2] = {1.0f, 0.0f};
    while (!env.done()) {
      env.step(full, obs.data(), mask.data());
      social_sum[payment] += env.info().reward.social;
    }
    ledger[payment] = env.info().episode;
    EXPECT_EQ(ledger[payment].end, EpisodeEnd::kSuccess);
  }
  for (const EpisodeLedger& l : ledger) {
    EXPECT_EQ(l.proxemic_violations, 11);
    EXPECT_EQ(l.proxemic_entries, 1);
  }
  // The robot at full speed and a standing human: R_i = -R_v * 1.0 (- R_prox when paid), M = 1
  // while the human is within r_SI; the penalties differ by the 10 steps inside after the entry.
  EXPECT_NEAR(social_sum[0] - social_sum[1], -1.1 * 10, 1e-9);
  EXPECT_NEAR(ledger[0].human_return, social_sum[0], 1e-9);
  EXPECT_NEAR(ledger[1].human_return, social_sum[1], 1e-9);
}

TEST(Env, TrainingRewardChangesTheRobotRewardButNotTheMetrics) {
  // Two envs on the same episode, one with the personal-space penalty switched off for the robot
  // (the reward warm-up's start): same world, same human_return, different robot reward whenever
  // the robot is inside a personal space.
  Env paper(circle_config()), warm(circle_config());
  RewardWeights no_prox = paper.config().reward;
  no_prox.proxemic = 0.0;
  warm.set_training_reward(no_prox);
  std::vector<float> oa(paper.obs_size()), ob(warm.obs_size()), ma(7), mb(7);
  paper.reset(3, oa.data(), ma.data());
  warm.reset(3, ob.data(), mb.data());
  Rng rng(5);
  int steps_with_violation = 0;
  while (!paper.done()) {
    float act[2];
    random_action(rng, act);
    const StepResult a = paper.step(act, oa.data(), ma.data());
    const StepResult b = warm.step(act, ob.data(), mb.data());
    // R_prox is paid per entry (reward.proxemic_payment's default).
    if (!paper.info().events.robot_entries.empty()) {
      ++steps_with_violation;
      EXPECT_GT(b.reward, a.reward);
    } else {
      EXPECT_EQ(b.reward, a.reward);
    }
  }
  EXPECT_EQ(hash_world(paper.world()), hash_world(warm.world()));
  EXPECT_GT(steps_with_violation, 0);
  EXPECT_EQ(paper.info().episode.human_return, warm.info().episode.human_return);
  EXPECT_EQ(paper.info().episode.proxemic_violations, warm.info().episode.proxemic_violations);
  RewardWeights bad = no_prox;
  bad.proxemic = -1.0;
  EXPECT_THROW(warm.set_training_reward(bad), std::invalid_argument);
}

TEST(Env, NonFiniteActionIsRejectedOrZeroed) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float bad[2] = {nan, 0.5f};
  {
    Env env(circle_config(0));
    std::vector<float> obs(env.obs_size()), mask(7);
    env.reset(3, obs.data(), mask.data());
    const uint64_t before = hash_world(env.world());
    EXPECT_THROW(env.step(bad, obs.data(), mask.data()), std::invalid_argument);
    EXPECT_EQ(hash_world(env.world()), before);  // the world did not move
  }
  {
    EnvConfig cfg = circle_config(0);
    cfg.invalid_action = InvalidActionPolicy::kZero;
    Env env(cfg), ref(circle_config(0));
    std::vector<float> obs(env.obs_size()), mask(7);
    env.reset(3, obs.data(), mask.data());
    ref.reset(3, obs.data(), mask.data());
    env.step(bad, obs.data(), mask.data());
    const float zeroed[2] = {0.0f, 0.5f};
    ref.step(zeroed, obs.data(), mask.data());
    EXPECT_EQ(env.info().invalid_action_components, 1);
    EXPECT_EQ(hash_world(env.world()), hash_world(ref.world()));
    for (const Vec2& p : env.world().pos) EXPECT_TRUE(is_finite(p));
  }
}

TEST(Env, SaveAndLoadStateContinuesBitForBit) {
  Env a(circle_config()), b(circle_config());
  std::vector<float> oa(a.obs_size()), ob(b.obs_size()), ma(7), mb(7);
  a.reset(11, oa.data(), ma.data());
  b.reset(99, ob.data(), mb.data());  // b starts elsewhere; loading must overwrite everything
  Rng rng(5);
  float act[2];
  for (int t = 0; t < 10; ++t) {
    random_action(rng, act);
    a.step(act, oa.data(), ma.data());
  }
  BinaryWriter w;
  a.save_state(w);
  BinaryReader r(w.data());
  b.load_state(r);
  Rng rng_b = rng;
  for (int t = 0; t < 20 && !a.done(); ++t) {
    random_action(rng, act);
    a.step(act, oa.data(), ma.data());
    random_action(rng_b, act);
    b.step(act, ob.data(), mb.data());
    EXPECT_EQ(oa, ob);
  }
  EXPECT_EQ(hash_world(a.world()), hash_world(b.world()));
  // A truncated blob is an error, not a crash.
  const std::string cut = w.data().substr(0, w.data().size() / 2);
  BinaryReader bad(cut);
  EXPECT_THROW(b.load_state(bad), std::runtime_error);
}

}  // namespace
}  // namespace sinav

namespace sinav {
namespace {

TEST(Env, TrainingHumanRobotSpaceAppliesToTheEpisodesThatStartAfterIt) {
  EnvConfig half = circle_config(0);
  half.scenario.sim.human_robot_space = 0.5;
  EnvConfig full = circle_config(0);
  full.scenario.sim.human_robot_space = 1.0;
  VecEnv a(half, 2, 7), b(full, 2, 7);
  a.set_training_human_robot_space(1.0);
  a.reset();
  b.reset();
  EXPECT_EQ(a.env(0).scene().config.human_robot_space, 1.0);
  // Then every step (auto-resets included) is the full-space world's.
  Rng rng(3);
  std::vector<float> act(4);
  for (int t = 0; t < 400; ++t) {
    random_action(rng, &act[0]);
    random_action(rng, &act[2]);
    a.step(act.data());
    b.step(act.data());
    ASSERT_EQ(hash_world(a.env(1).world()), hash_world(b.env(1).world())) << "step " << t;
  }
  EXPECT_THROW(a.set_training_human_robot_space(1.5), std::invalid_argument);
}

// The safety shield inside the env (env.shield, for training with it in the loop): a vetoed
// action is replaced before the robot moves, and each vetoed step's reward loses
// env.shield_penalty; without env.shield the env is what it was.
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
