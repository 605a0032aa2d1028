// Metrics on hand-written episodes (SPEC §8).
#include "sinav/eval/evaluate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include "fixtures.h"
#include "sinav/base/rng.h"
#include "sinav/eval/shielded_policy.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

using test::agent;

ScenarioSpec fixed_scene(std::vector<AgentParams> agents) {
  ScenarioSpec spec;
  spec.name = "hand";
  const Scene scene = test::scene_of(std::move(agents));
  spec.sim = scene.config;
  spec.kind = FileScenario{"hand", scene.agents, 0.0};  // time limit 0: from the robot's distance
  return spec;
}

TEST(Metrics, RatiosAndMeanStd) {
  EXPECT_DOUBLE_EQ(distance_ratio(6.0, {0, 0}, {3, 4}), 1.2);
  EXPECT_DOUBLE_EQ(time_ratio(10.0, {0, 0}, {3, 4}, 0.5), 1.0);
  const MeanStd m = mean_std({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(1.25));  // population std
  EXPECT_EQ(m.count, 4);
  EXPECT_EQ(mean_std({}).count, 0);
}

// The robot drives straight from (-3, 0) to (3, 0) past a standing human at (0, 0.9) with
// r_prox 0.5: surface distance < 0.5 while |x| < sqrt(1.1^2 - 0.9^2) = 0.632, i.e. at
// x = -0.6, -0.4, ..., 0.6: 7 (step, human) violations.
TEST(Evaluate, CountsViolationsPerStepAndHumanReturnWithTrueRadii) {
  AgentParams human = agent({0.0, 0.9}, {0.0, 0.9}, 1.0, 0.5, 0.5);
  human.policy = HumanPolicy::kStatic;
  const ScenarioSpec spec = fixed_scene({agent({-3, 0}, {3, 0}), human});
  const RobotPolicy straight = baseline_robot_policy(BaselinePolicy::kStraight);
  const EnvConfig cfg = eval_env_config(spec, straight);
  EpisodeRecord rec;
  const EpisodeMetrics m = run_eval_episode(cfg, straight, 1, &rec);
  EXPECT_EQ(m.end, EpisodeEnd::kSuccess);
  EXPECT_EQ(m.steps, 29);  // x = -2.8 ... 2.8, within 0.2 m of the goal
  EXPECT_EQ(m.proxemic_violations, 7);
  EXPECT_EQ(m.proxemic_entries, 1);
  // The human is within r_SI (centre < 3 m) on all 29 steps: speed gap 1.0 each step, plus R_prox
  // once, for the one entry (human_return counts as the reward pays: per entry by default).
  EXPECT_NEAR(m.human_return, 29 * -0.052 + 1 * -1.1, 1e-9);
  EXPECT_NEAR(m.robot_distance_ratio, 5.8 / 6.0, 1e-9);
  EXPECT_NEAR(m.robot_time_ratio, 5.8 / 6.0, 1e-9);
  int marked = 0;
  for (const RecordedStep& s : rec.steps) marked += static_cast<int>(s.robot_violations.size());
  EXPECT_EQ(marked, 7);
  EXPECT_EQ(rec.steps.size(), 30u);  // the initial state + 29 steps
}

TEST(Evaluate, HumansKeepWalkingAfterTheRobotsSuccess) {
  // The robot is 1 m from its goal; a human far away walks 7.9 m at 1 m/s (not a multiple of the
  // 0.2 m step, so the 0.2 m goal tolerance is not met at a rounding boundary).
  const ScenarioSpec spec =
      fixed_scene({agent({0, 0}, {1, 0}), agent({-20, 5}, {-12.1, 5}, 1.0, 0.5, 0.0)});
  const RobotPolicy straight = baseline_robot_policy(BaselinePolicy::kStraight);
  EpisodeRecord rec;
  const EpisodeMetrics m = run_eval_episode(eval_env_config(spec, straight), straight, 1, &rec);
  EXPECT_EQ(m.end, EpisodeEnd::kSuccess);
  EXPECT_EQ(m.steps, 4);  // 0.8 m in 4 steps of 0.2 m
  ASSERT_EQ(m.humans_arrived, 1);
  // The human is within 0.2 m of its goal after 7.8 m in 7.8 s (39 steps).
  EXPECT_NEAR(m.human_distance_ratios[0], 7.8 / 7.9, 1e-9);
  EXPECT_NEAR(m.human_time_ratios[0], 7.8 / 7.9, 1e-9);
  EXPECT_FALSE(rec.steps.back().robot_active);
  EXPECT_EQ(rec.steps.size(), 40u);
  // The parked robot did not move.
  EXPECT_EQ(rec.steps.back().world.pos[0], rec.steps[4].world.pos[0]);
}

TEST(Evaluate, SameSeedsSameNumbers) {
  const ScenarioSpec spec = named_scenario("circle_crossing_he");
  const RobotPolicy orca = baseline_robot_policy(BaselinePolicy::kOrca);
  EvalOptions opt;
  opt.episodes = 20;
  opt.seed = 5;
  const EvalResult a = evaluate(eval_env_config(spec, orca), orca, opt);
  const EvalResult b = evaluate(eval_env_config(spec, orca), orca, opt);
  ASSERT_EQ(a.episodes.size(), 20u);
  for (size_t e = 0; e < a.episodes.size(); ++e) {
    EXPECT_EQ(a.episodes[e].steps, b.episodes[e].steps);
    EXPECT_EQ(a.episodes[e].human_return, b.episodes[e].human_return);
    EXPECT_EQ(a.episodes[e].human_time_ratios, b.episodes[e].human_time_ratios);
  }
  EXPECT_EQ(a.summary.proxemic_violations, b.summary.proxemic_violations);
  EXPECT_EQ(a.summary.success + a.summary.collisions + a.summary.timeouts, 20);
  opt.seed = 6;
  const EvalResult c = evaluate(eval_env_config(spec, orca), orca, opt);
  EXPECT_NE(a.summary.human_return.mean, c.summary.human_return.mean);
}

TEST(Evaluate, RejectsAScenarioWithMoreHumansThanThePolicyObserves) {
  RobotPolicy p = baseline_robot_policy(BaselinePolicy::kOrca);
  p.observation.max_humans = 3;
  EXPECT_THROW(eval_env_config(resolve_scenario("circle_crossing_ho", 7), p),
               std::invalid_argument);
}

// Among recorded people, a collision with someone in the scene for less than kNewcomerSeconds is
// a newcomer's, and one at the very step the person appeared is "on appearance". Checked against
// the episode's record: the person the robot touches at its last step and that person's first step.
TEST(Evaluate, TellsCollisionsWithPeopleWhoJustAppeared) {
  const RobotPolicy straight = baseline_robot_policy(BaselinePolicy::kStraight);
  const EnvConfig cfg = eval_env_config(named_scenario("univ"), straight);
  int collisions = 0, newcomers = 0, on_appearance = 0;
  for (int e = 0; e < 40; ++e) {
    EpisodeRecord rec;
    const EpisodeMetrics m = run_eval_episode(cfg, straight, mix_seed(1000, e), &rec);
    if (m.end != EpisodeEnd::kCollision) {
      EXPECT_FALSE(m.hit_by_newcomer || m.hit_on_appearance);
      continue;
    }
    ++collisions;
    const Scene& scene = rec.scene;
    const World& last = rec.steps.back().world;
    bool newcomer = false, appeared = false;
    for (int i = 1; i < scene.num_agents(); ++i) {
      if (!agent_present(scene, last.step, i)) continue;
      const double gap =
          norm(last.pos[i] - last.pos[0]) - scene.agents[0].radius - scene.agents[i].radius;
      if (gap > 0.0) continue;
      const int64_t in_scene = last.step - scene.tracks[i].first_step;
      newcomer = newcomer || in_scene * scene.config.dt < kNewcomerSeconds - 1e-9;
      appeared = appeared || in_scene == 0;
    }
    EXPECT_EQ(m.hit_by_newcomer, newcomer) << "episode " << e;
    EXPECT_EQ(m.hit_on_appearance, appeared) << "episode " << e;
    newcomers += newcomer;
    on_appearance += appeared;
  }
  // `straight` crosses univ's crowd blind: most of its episodes end in a collision, a few with
  // someone who appeared on it.
  EXPECT_GT(collisions, 20);
  EXPECT_GT(on_appearance, 0);
  EXPECT_GE(newcomers, on_appearance);
  EXPECT_LT(newcomers, collisions);
}

// A stop signal is honoured within one step, whatever the policy (the planners, the shield) and
// however long the episode: a policy that sets the stop flag while acting is not asked to act
// again, and the unfinished episode is left out (it waited for the episode's end: 228 s for a
// predictive episode on a 100 km scene).
TEST(Evaluate, AStopIsHonouredWithinOneStep) {
  struct Case {
    RobotPolicy policy;
    ScenarioSpec spec;
  };
  ScenarioSpec zara1 = named_scenario("zara1");
  zara1.sim.kinematics = Kinematics::kHolonomic;
  const ScenarioSpec circle = named_scenario("circle_crossing_ho");
  const std::vector<Case> cases = {
      {baseline_robot_policy(BaselinePolicy::kPredictive), circle},
      {baseline_robot_policy(BaselinePolicy::kPredictive), zara1},
      {shielded_policy(baseline_robot_policy(BaselinePolicy::kStraight)), zara1},
      {baseline_robot_policy(BaselinePolicy::kOracle), zara1},
      {baseline_robot_policy(BaselinePolicy::kOracleSeen), zara1},
      {baseline_robot_policy(BaselinePolicy::kOrca), circle}};
  for (const Case& c : cases) {
    const EnvConfig cfg = eval_env_config(c.spec, c.policy);
    EvalOptions all;
    all.episodes = 2;
    all.seed = 3;
    const int first_steps = evaluate(cfg, c.policy, all).episodes.at(0).steps;
    ASSERT_GT(first_steps, 4);
    for (const int stop_at : {3, first_steps + 2}) {
      std::atomic<bool> stop{false};
      int calls = 0;
      RobotPolicy stopping = c.policy;
      stopping.act = [&](const Env& env, const float* obs, const float* mask, float* action) {
        c.policy.act(env, obs, mask, action);
        if (++calls == stop_at) stop = true;  // a signal arrives during this step
      };
      EvalOptions opt = all;
      opt.stop = &stop;
      const EvalResult r = evaluate(cfg, stopping, opt);
      EXPECT_TRUE(r.interrupted) << c.policy.name;
      EXPECT_EQ(calls, stop_at) << c.policy.name << " " << c.spec.name;
      EXPECT_EQ(r.episodes.size(), stop_at < first_steps ? 0u : 1u) << c.policy.name;
    }
  }
}

// The same for random scenes within the limits (positions within ±100 km, goals up to 100 km
// away, up to 40 people, time limits up to 1e6 s) and a signal at a random step.
TEST(Evaluate, AStopIsHonouredWithinOneStepInRandomScenes) {
  Rng rng(37);
  const std::vector<RobotPolicy> policies = {
      baseline_robot_policy(BaselinePolicy::kPredictive),
      shielded_policy(baseline_robot_policy(BaselinePolicy::kStraight)),
      shielded_policy(baseline_robot_policy(BaselinePolicy::kPredictive))};
  for (int trial = 0; trial < 12; ++trial) {
    const Vec2 start{rng.uniform(-1e5, 1e5), rng.uniform(-1e5, 1e5)};
    const double distance = std::pow(10.0, rng.uniform(1.0, 5.0));
    const double heading = rng.uniform(0.0, 2.0 * kPi);
    Vec2 goal = start + Vec2{std::cos(heading), std::sin(heading)} * distance;
    goal = {std::clamp(goal.x, -1e5, 1e5), std::clamp(goal.y, -1e5, 1e5)};
    std::vector<AgentParams> agents = {agent(start, goal)};
    const int people = static_cast<int>(rng.below(41));
    for (int i = 0; i < people; ++i) {
      const Vec2 at = start + Vec2{rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0)};
      if (norm(at - start) < 1.0) continue;
      agents.push_back(agent(at, start + (start - at)));
    }
    ScenarioSpec spec = fixed_scene(agents);
    std::get<FileScenario>(spec.kind).time_limit = std::pow(10.0, rng.uniform(1.5, 6.0));
    if (rng.bernoulli(0.5)) spec.sim.kinematics = Kinematics::kHolonomic;
    const RobotPolicy& inner = policies[trial % policies.size()];
    const int stop_at = 1 + static_cast<int>(rng.below(30));
    std::atomic<bool> stop{false};
    int calls = 0;
    RobotPolicy stopping = inner;
    stopping.act = [&](const Env& env, const float* obs, const float* mask, float* action) {
      inner.act(env, obs, mask, action);
      if (++calls == stop_at) stop = true;
    };
    EvalOptions opt;
    opt.episodes = 1'000'000;
    opt.stop = &stop;
    const EvalResult r = evaluate(eval_env_config(spec, stopping), stopping, opt);
    EXPECT_TRUE(r.interrupted) << "trial " << trial;
    EXPECT_EQ(calls, stop_at) << "trial " << trial << ", " << inner.name;
    int64_t finished_steps = 0;
    for (const EpisodeMetrics& m : r.episodes) finished_steps += m.steps;
    EXPECT_LE(finished_steps, stop_at) << "trial " << trial;
  }
}

}  // namespace
}  // namespace sinav
