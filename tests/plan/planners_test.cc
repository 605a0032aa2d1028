// The planning robots (include/sinav/plan/planners.h, docs/recorded.md): the oracle, which knows
// the recorded people's future, never collides and arrives, and refuses scenes and kinematics it
// cannot plan for; the predictive robot avoids what it can foresee, holonomic or unicycle, and
// escapes when hemmed in; the seen-oracle knows only who has appeared.
#include "sinav/plan/planners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fixtures.h"
#include "sinav/env/episode.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/plan/prediction.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

Scene holonomic_scene(const std::string& name, uint64_t seed) {
  ScenarioSpec spec = named_scenario(name);
  spec.sim.kinematics = Kinematics::kHolonomic;
  return make_scene(spec, seed);
}

// zara1 (seed 3) with every person moved 700 m away: nobody in the robot's way.
Scene zara1_without_people() {
  Scene scene = holonomic_scene("zara1", 3);
  for (Track& t : scene.tracks) {
    for (Vec2& p : t.pos) p = p + Vec2{500.0, 500.0};
  }
  for (int i = 1; i < scene.num_agents(); ++i) scene.agents[i].start += Vec2{500.0, 500.0};
  return scene;
}

EpisodeEnd run(const Scene& scene, BaselinePolicy policy, EpisodeLedger* out = nullptr) {
  SimWorkspace ws;
  const EpisodeLedger e = run_baseline_episode(scene, policy, ws);
  if (out != nullptr) *out = e;
  return e.end;
}

TEST(OracleRobot, ArrivesWithoutACollisionAmongReplayedPeople) {
  for (const char* name : {"eth", "hotel", "univ", "zara1", "zara2"}) {
    int straight_collisions = 0;
    for (uint64_t seed = 0; seed < 8; ++seed) {
      const Scene scene = holonomic_scene(name, seed);
      EXPECT_EQ(run(scene, BaselinePolicy::kOracle), EpisodeEnd::kSuccess)
          << name << " seed " << seed;
      straight_collisions += run(scene, BaselinePolicy::kStraight) == EpisodeEnd::kCollision;
    }
    // The scenes are not empty of danger: the robot that drives straight is hit somewhere.
    if (std::string(name) == "univ") {
      EXPECT_GT(straight_collisions, 0);
    }
  }
}

// With the people moved out of the way the plan is the straight line: it arrives within a step
// of |goal - start| / v_pref, every step at most v_pref dt long.
TEST(OracleRobot, TakesTheStraightLineWhenNobodyIsInTheWay) {
  const Scene scene = zara1_without_people();
  const RobotPlan plan = plan_oracle(scene);
  ASSERT_TRUE(plan.arrives);
  const AgentParams& robot = scene.agents[0];
  const double ideal_steps = norm(robot.goal - robot.start) / (robot.v_pref * scene.config.dt);
  EXPECT_LE(static_cast<double>(plan.positions.size() - 1), std::ceil(ideal_steps) + 1.0);
  for (size_t k = 1; k < plan.positions.size(); ++k) {
    EXPECT_LE(norm(plan.positions[k] - plan.positions[k - 1]),
              robot.v_pref * scene.config.dt + 1e-9);
  }
  EXPECT_LE(norm(plan.positions.back() - robot.goal), scene.config.goal_tolerance);
}

// The predictive robot searches only its horizon (2 s) and goes on in a straight line: with
// nobody near, the plan from the start reaches the goal as fast as the oracle's, in steps of at
// most v_pref dt, and ends within the goal tolerance.
TEST(PredictiveRobot, PlansBeyondItsHorizonInAStraightLine) {
  const Scene scene = zara1_without_people();
  const World world = initial_world(scene);
  const RobotPlan plan = plan_predictive(scene, world);
  ASSERT_TRUE(plan.arrives);
  const AgentParams& robot = scene.agents[0];
  EXPECT_GT(plan.positions.size(), static_cast<size_t>(predict_horizon_steps(scene)) + 1);
  EXPECT_EQ(plan.positions.size(), plan_oracle(scene).positions.size());
  for (size_t k = 1; k < plan.positions.size(); ++k) {
    EXPECT_LE(norm(plan.positions[k] - plan.positions[k - 1]),
              robot.v_pref * scene.config.dt + 1e-9);
  }
  EXPECT_LE(norm(plan.positions.back() - robot.goal), scene.config.goal_tolerance);
}

std::string error_of(const Scene& scene) {
  try {
    plan_oracle(scene);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OracleRobot, RefusesWhatItCannotPlanFor) {
  EXPECT_NE(error_of(make_scene(named_scenario("eth"), 0)).find("sim.kinematics=holonomic"),
            std::string::npos);
  EXPECT_NE(error_of(holonomic_scene("eth_reactive", 0)).find("react"), std::string::npos);
  ScenarioSpec circle = named_scenario("circle_crossing");
  circle.sim.kinematics = Kinematics::kHolonomic;
  EXPECT_NE(error_of(make_scene(circle, 0)).find("scene 'circle_crossing' holds simulated people"),
            std::string::npos);
  // Nobody at all was "the people react to the robot".
  Scene nobody = test::scene_of({test::agent({0, 0}, {5, 0})});
  nobody.config.kinematics = Kinematics::kHolonomic;
  EXPECT_NE(error_of(nobody).find("scene 'test' has nobody in it"), std::string::npos)
      << error_of(nobody);
}

// Straight is hit; the predictive robot (and the oracle) step aside and arrive. The unicycle
// follows the predictive robot's holonomic plan by turning toward it and replanning.
TEST(PredictiveRobot, StepsAsideForSomeoneWalkingAtIt) {
  for (Kinematics kinematics : {Kinematics::kHolonomic, Kinematics::kUnicycle}) {
    const Scene scene = test::head_on_walker(kinematics);
    const bool unicycle = kinematics == Kinematics::kUnicycle;
    EXPECT_EQ(run(scene, BaselinePolicy::kStraight), EpisodeEnd::kCollision) << unicycle;
    EpisodeLedger predictive;
    EXPECT_EQ(run(scene, BaselinePolicy::kPredictive, &predictive), EpisodeEnd::kSuccess)
        << unicycle;
    EXPECT_LT(predictive.robot_time, 8.0 * 1.25) << unicycle;  // a step aside, not a wait
  }
  EXPECT_EQ(run(test::head_on_walker(Kinematics::kHolonomic), BaselinePolicy::kOracle),
            EpisodeEnd::kSuccess);
}

// Hemmed in on every side (every cell within a step closer to someone than the plan's clearance),
// the predictive robot's one move is the escape from backing away from the person foreseen
// nearest: away from them, not toward the goal past them.
TEST(PredictiveRobot, EscapesWhenHemmedIn) {
  Scene scene = test::scene_of({test::agent({0, 0}, {10, 0}), test::agent({0.63, 0}, {-10, 0}),
                                test::agent({0, 0.62}, {0, 10}), test::agent({0, -0.62}, {0, -10}),
                                test::agent({-0.62, 0}, {-10, 0})});
  scene.config.kinematics = Kinematics::kHolonomic;
  World world = initial_world(scene);
  world.vel[1] = {-0.3, 0.0};  // the nearest a step ahead, 0.57 m from the robot
  const RobotPlan plan = plan_predictive(scene, world);
  ASSERT_EQ(plan.positions.size(), 2u);
  EXPECT_FALSE(plan.arrives);
  const Vec2 move = plan.positions[1] - world.pos[0];
  EXPECT_LT(move.x, -0.1) << move.x << ", " << move.y;
  EXPECT_NEAR(norm(move), scene.agents[0].v_pref * scene.config.dt, 1e-9);
}

// The seen-oracle knows a recorded person's future only from the step the person appears. With
// everyone there from the start it is the oracle; someone who appears later is unknown until
// then (its first plan is the one without that person), avoided after it if there is time, and
// walks into it if it appears on the robot, where the oracle had kept away.
TEST(SeenOracle, KnowsOnlyThePeopleWhoHaveAppeared) {
  const Scene present = test::head_on_walker(Kinematics::kHolonomic);
  EXPECT_EQ(plan_oracle_seen(present, initial_world(present)).positions,
            plan_oracle(present).positions);
  EpisodeLedger oracle, seen;
  ASSERT_EQ(run(present, BaselinePolicy::kOracle, &oracle), EpisodeEnd::kSuccess);
  ASSERT_EQ(run(present, BaselinePolicy::kOracleSeen, &seen), EpisodeEnd::kSuccess);
  EXPECT_EQ(seen.robot_time, oracle.robot_time);

  Scene later = present;
  later.tracks[1].first_step = 12;  // appears 7.6 m ahead, about 3 s before they would meet
  Scene nobody = present;
  nobody.tracks[1].first_step = 1000;  // never in the scene
  const RobotPlan first = plan_oracle_seen(later, initial_world(later));
  EXPECT_EQ(first.positions, plan_oracle(nobody).positions);
  EXPECT_NE(first.positions, plan_oracle(later).positions);
  EXPECT_EQ(run(later, BaselinePolicy::kOracleSeen), EpisodeEnd::kSuccess);

  // Someone who appears at step 10 where the robot's straight way has taken it (x = 2 m).
  Scene on_robot = present;
  on_robot.tracks[1].first_step = 10;
  for (size_t k = 0; k < on_robot.tracks[1].pos.size(); ++k) {
    on_robot.tracks[1].pos[k] = {2.0 - 0.25 * static_cast<double>(k), 0.0};
  }
  // Before it appears a person waits where it will appear.
  on_robot.agents[1].start = on_robot.agents[1].goal = on_robot.tracks[1].pos[0];
  EpisodeLedger hit;
  EXPECT_EQ(run(on_robot, BaselinePolicy::kOracleSeen, &hit), EpisodeEnd::kCollision);
  EXPECT_NEAR(hit.robot_time, 10 * on_robot.config.dt, 1e-9);
  EXPECT_EQ(run(on_robot, BaselinePolicy::kOracle), EpisodeEnd::kSuccess);
}

TEST(SeenOracle, RefusesWhatTheOracleRefuses) {
  const Scene unicycle = make_scene(named_scenario("eth"), 0);
  EXPECT_THROW(plan_oracle_seen(unicycle, initial_world(unicycle)), std::invalid_argument);
  const Scene reactive = holonomic_scene("eth_reactive", 0);
  EXPECT_THROW(plan_oracle_seen(reactive, initial_world(reactive)), std::invalid_argument);
}

}  // namespace
}  // namespace sinav
