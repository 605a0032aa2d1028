// The episode ledger and the baseline runner (src/env/episode.cc): the ledger sums exactly what
// the events report, the end rules keep their order, and a baseline episode's ledger agrees with
// the events it observed step by step.
#include "sinav/env/episode.h"

#include <gtest/gtest.h>

#include "sinav/env/scenario.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

TEST(EpisodeLedger, AddsTheStepsEventsAndRewards) {
  Scene scene = make_scene(named_scenario("passing_prox"), 0);
  World world = initial_world(scene);
  EpisodeLedger ledger;
  StepEvents events;
  events.robot_violations = {1, 2};
  events.human_collisions = 1;
  events.human_violations = 3;
  world.time = 0.2;
  world.path_length[0] = 0.25;
  ledger.add_step(world, events, EpisodeEnd::kRunning, 1.5, -0.5);
  events.robot_violations = {2};
  events.human_collisions = 0;
  events.human_violations = 1;
  world.time = 0.4;
  world.path_length[0] = 0.5;
  ledger.add_step(world, events, EpisodeEnd::kTimeout, -2.0, -0.25);
  EXPECT_EQ(ledger.steps, 2);
  EXPECT_EQ(ledger.proxemic_violations, 3);
  EXPECT_EQ(ledger.human_human_collisions, 1);
  EXPECT_EQ(ledger.human_human_violations, 4);
  EXPECT_DOUBLE_EQ(ledger.ep_return, -0.5);
  EXPECT_DOUBLE_EQ(ledger.human_return, -0.75);
  EXPECT_EQ(ledger.robot_time, 0.4);
  EXPECT_EQ(ledger.robot_path_length, 0.5);
  EXPECT_EQ(ledger.end, EpisodeEnd::kTimeout);
}

TEST(RobotEpisodeEnd, CollisionBeatsSuccessBeatsTimeout) {
  Scene scene = make_scene(named_scenario("passing_prox"), 0);
  World world = initial_world(scene);
  StepEvents events;
  EXPECT_EQ(robot_episode_end(scene, world, events), EpisodeEnd::kRunning);
  world.time = scene.time_limit;
  EXPECT_EQ(robot_episode_end(scene, world, events), EpisodeEnd::kTimeout);
  events.robot_at_goal = true;
  EXPECT_EQ(robot_episode_end(scene, world, events), EpisodeEnd::kSuccess);
  events.robot_collisions = {1};
  EXPECT_EQ(robot_episode_end(scene, world, events), EpisodeEnd::kCollision);
  EXPECT_STREQ(episode_end_name(EpisodeEnd::kCollision), "collision");
}

TEST(BaselineEpisode, LedgerAgreesWithTheObservedEvents) {
  for (BaselinePolicy policy : {BaselinePolicy::kStraight, BaselinePolicy::kOrca}) {
    const Scene scene = make_scene(named_scenario("circle_crossing_he"), 3);
    SimWorkspace ws;
    int steps = 0, violations = 0, calls = 0;
    double last_time = -1.0;
    const EpisodeLedger ledger =
        run_baseline_episode(scene, policy, ws, [&](const World& w, const StepEvents* e) {
          ++calls;
          if (e == nullptr) return;  // the initial state
          ++steps;
          violations += static_cast<int>(e->robot_violations.size());
          last_time = w.time;
        });
    EXPECT_EQ(calls, steps + 1);
    EXPECT_EQ(ledger.steps, steps);
    EXPECT_EQ(ledger.proxemic_violations, violations);
    EXPECT_EQ(ledger.robot_time, last_time);
    EXPECT_NE(ledger.end, EpisodeEnd::kRunning);
    EXPECT_GT(ledger.straight_distance, 0.0);
  }
}

// Fig. 6's contrast in the world where humans keep their whole space from the robot: walking
// humans step out of the way of a robot that drives straight on, standing ones cannot.
TEST(BaselineEpisode, StandingPeopleCannotGiveWayWalkingOnesDo) {
  auto entries = [](const std::string& name) {
    ScenarioSpec spec = named_scenario(name);
    spec.sim.human_robot_space = 1.0;
    SimWorkspace ws;
    const EpisodeLedger l = run_baseline_episode(make_scene(spec, 0), BaselinePolicy::kStraight, ws,
                                                 [](const World&, const StepEvents*) {});
    EXPECT_EQ(l.end, EpisodeEnd::kSuccess) << name;
    return l.proxemic_entries;
  };
  EXPECT_EQ(entries("passing_prox"), 0);
  EXPECT_EQ(entries("standing_prox"), 2);
  EXPECT_EQ(entries("standing_noprox"), 0);
}

}  // namespace
}  // namespace sinav
