// The planners' search and its cost (include/sinav/plan/crossing_search.h): counted in operations
// (RobotPlan::work, shield_veto's work), it is bounded per step whatever the scene's distances,
// crowd size and time limit. The planners' behaviour: planners_test.cc, safety_shield_test.cc.
#include "sinav/plan/crossing_search.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fixtures.h"
#include "sinav/plan/baseline_driver.h"
#include "sinav/plan/planners.h"
#include "sinav/plan/prediction.h"
#include "sinav/plan/safety_shield.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

// A robot from `start` toward a goal `distance` m away along x, and `people` walkers coming at it
// along its line from 2 m ahead, with a time limit.
Scene head_on(Vec2 start, double distance, int people, double time_limit) {
  std::vector<AgentParams> agents = {test::agent(start, start + Vec2{distance, 0.0})};
  for (int i = 0; i < people; ++i) {
    const Vec2 at = start + Vec2{2.0 + 0.8 * i, 0.1 * (i % 2)};
    agents.push_back(test::agent(at, at - Vec2{20.0, 0.0}));
  }
  Scene scene = test::scene_of(std::move(agents));
  scene.time_limit = time_limit;
  return scene;
}

World walking(const Scene& scene) {
  World w = initial_world(scene);
  for (int i = 1; i < scene.num_agents(); ++i) w.vel[i] = {-1.0, 0.0};
  return w;
}

// The regression of the unbounded search: the predictive robot planned over a band as long as its
// path, so 100 km cost 8 s a step. Now a goal 10 m or 100 km away costs the same search, with the
// same moves within the horizon; only the plan's straight line beyond the horizon is longer, at
// most one position per step of the episode (kMaxEpisodeSteps).
TEST(PlannerCost, DoesNotGrowWithTheDistanceToTheGoal) {
  for (const Kinematics k : {Kinematics::kUnicycle, Kinematics::kHolonomic}) {
    // No straight line reaches the goal in 100 s from 1 km or from 100 km: the same search.
    Scene near = head_on({0.0, 0.0}, 1000.0, 3, 100.0);
    Scene far = head_on({-50000.0, 0.0}, 100000.0, 3, 100.0);
    near.config.kinematics = far.config.kinematics = k;
    const RobotPlan a = plan_predictive(near, walking(near));
    const RobotPlan b = plan_predictive(far, walking(far));
    EXPECT_EQ(a.work, b.work);
    EXPECT_LT(b.work, 2'000'000);
    const int64_t horizon = predict_horizon_steps(near);
    ASSERT_GT(static_cast<int64_t>(b.positions.size()), horizon);
    for (int64_t s = 1; s <= horizon; ++s) {
      EXPECT_NEAR(a.positions[s].x - a.positions[0].x, b.positions[s].x - b.positions[0].x, 1e-6);
      EXPECT_NEAR(a.positions[s].y, b.positions[s].y, 1e-6);
    }
    // Within the episode cap, 10 m and 10 km: the same search, the longer straight line after it.
    const double cap = kMaxEpisodeSteps * near.config.dt;
    Scene ten_m = head_on({0.0, 0.0}, 10.0, 3, cap), ten_km = head_on({0.0, 0.0}, 1e4, 3, cap);
    ten_m.config.kinematics = ten_km.config.kinematics = k;
    const RobotPlan c = plan_predictive(ten_m, walking(ten_m));
    const RobotPlan d = plan_predictive(ten_km, walking(ten_km));
    ASSERT_TRUE(c.arrives && d.arrives);
    EXPECT_EQ(c.work - static_cast<int64_t>(c.positions.size()),
              d.work - static_cast<int64_t>(d.positions.size()));
    EXPECT_LE(static_cast<int64_t>(d.positions.size()), kMaxEpisodeSteps + 1);
    // The shield, vetoing a full-speed action at the walkers, plans the same way.
    int64_t near_work = 0, far_work = 0;
    Vec2 r1, r2;
    EXPECT_TRUE(shield_veto(near, walking(near), {1.0, 0.0}, 0.6, &r1, &near_work));
    EXPECT_TRUE(shield_veto(far, walking(far), {1.0, 0.0}, 0.6, &r2, &far_work));
    EXPECT_EQ(near_work, far_work);
    EXPECT_NEAR(r1.x, r2.x, 1e-9);
    EXPECT_NEAR(r1.y, r2.y, 1e-9);
  }
}

// The step the planners' grid takes is checked, naming the keys (it threw a bare sentence).
TEST(PlannerCost, ATooLongStepIsRefusedNamingTheKeys) {
  Scene scene = head_on({0.0, 0.0}, 10.0, 1, 100.0);
  scene.agents[0].v_pref = 10.0;
  scene.config.dt = 0.4;
  try {
    plan_predictive(scene, walking(scene));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.robot.v_pref or sim.dt"), std::string::npos);
  }
  EXPECT_NO_THROW(check_plan_step(10.0, 0.3));
  EXPECT_THROW(check_plan_step(10.0, 0.32), std::invalid_argument);
}

// Work per step of a robot whose step is at most 0.8 m (v_pref * dt): the window's layers (at
// most 805 moves for a step of 16 cells, over 161 rows of at most 5 words, 2 plans of 15 layers:
// about 20 M at dt 0.2), the straight line's tail (at most kMaxEpisodeSteps positions), and per
// person at most about 200 a layer and the shield's 47 x 45 tests of 11 predicted steps.
constexpr int64_t kBaseWork = 50'000'000;
constexpr int64_t kWorkPerPerson = 80'000;

// For random scenes within the documented limits — positions within ±100 km, goals up to 100 km
// away, 0 to 4096 people, time limits up to 1e6 s, robot speeds and time steps with a step of at
// most 0.8 m — every step of the predictive robot and of the shield (around `straight`) costs at
// most kBaseWork + kWorkPerPerson * people operations.
RC_GTEST_PROP(PlannerCost, BoundedPerStepWithinTheSceneLimits, ()) {
  const double x0 = *rc::gen::inRange(-100000, 100000);
  const double y0 = *rc::gen::inRange(-100000, 100000);
  const double heading = *rc::gen::inRange(0, 628) / 100.0;
  const double distance = std::pow(10.0, *rc::gen::inRange(0, 500) / 100.0);  // 1 m to 100 km
  const int people = *rc::gen::weightedElement<int>(
      {{10, 0}, {10, 1}, {10, 3}, {10, 10}, {6, 40}, {3, 200}, {1, 4096}});
  const double time_limit = std::pow(10.0, *rc::gen::inRange(0, 600) / 100.0);  // 1 s to 1e6 s
  const double dt = *rc::gen::elementOf(std::vector<double>{0.05, 0.1, 0.2, 0.4});
  const double v_pref = std::min(0.8 / dt, *rc::gen::inRange(1, 40) / 10.0);
  const bool holonomic = *rc::gen::arbitrary<bool>();

  const Vec2 start{x0, y0};
  const Vec2 dir{std::cos(heading), std::sin(heading)};
  Vec2 goal = start + dir * distance;
  goal = {std::clamp(goal.x, -1e5, 1e5), std::clamp(goal.y, -1e5, 1e5)};
  std::vector<AgentParams> agents = {test::agent(start, goal, v_pref)};
  Rng rng(static_cast<uint64_t>(people) * 7919 + static_cast<uint64_t>(distance));
  for (int i = 0; i < people; ++i) {
    const Vec2 at = start + Vec2{rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0)};
    agents.push_back(
        test::agent(at, at + Vec2{rng.uniform(-9, 9), rng.uniform(-9, 9)}, rng.uniform(0.3, 2.0)));
  }
  SimConfig cfg;
  cfg.dt = dt;
  cfg.kinematics = holonomic ? Kinematics::kHolonomic : Kinematics::kUnicycle;
  Scene scene = test::scene_of(std::move(agents), cfg);
  scene.time_limit = std::min(time_limit, kMaxEpisodeSteps * dt);
  World world = initial_world(scene);
  for (int i = 1; i < scene.num_agents(); ++i) {
    world.vel[i] = (scene.agents[i].goal - scene.agents[i].start) * (0.1 / dt);
  }

  const int64_t bound = kBaseWork + kWorkPerPerson * people;
  BaselineDriver predictive(BaselinePolicy::kPredictive);
  SimWorkspace ws;
  for (int step = 0; step < 2; ++step) {
    const int64_t before = predictive.plan_work();
    const Vec2 v = predictive.desired_velocity(scene, world);
    RC_ASSERT(predictive.plan_work() - before <= bound);
    int64_t shield_work = 0;
    Vec2 replacement;
    shield_veto(scene, world, {1.0, 0.0}, kShieldPolicyHoldSeconds, &replacement, &shield_work);
    RC_ASSERT(shield_work <= bound);
    step_world(scene, world, robot_motion_from_action(scene, world, action_toward(scene, world, v)),
               ws);
  }
}

}  // namespace
}  // namespace sinav
