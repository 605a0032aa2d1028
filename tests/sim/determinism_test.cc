// Determinism (STYLE.md §9): a fixed 200-step scenario hashed and compared with a committed
// constant, for no pool, a pool of 1 and a pool of 2 threads.
#include <gtest/gtest.h>

#include <cstdio>
#include <variant>

#include "fixtures.h"
#include "sinav/base/thread_pool.h"
#include "sinav/env/episode.h"
#include "sinav/env/scenario.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

// Steps a scene 200 times with the robot on the `orca` baseline (unicycle, via action_toward).
uint64_t hash_after_200_steps(const Scene& scene, ThreadPool* pool) {
  World w = initial_world(scene);
  SimWorkspace ws;
  AgentScratch robot_scratch;
  for (int k = 0; k < 200; ++k) {
    const Vec2 desired = baseline_desired_velocity(BaselinePolicy::kOrca, scene, w, robot_scratch);
    step_world(scene, w, robot_motion_from_action(scene, w, action_toward(scene, w, desired)), ws,
               pool);
  }
  return hash_world(w);
}

// Golden hashes, computed once with this implementation (x86-64, g++ 12, -ffp-contract=off).
// A change here means the simulation's results changed: say why in the commit.
// Today's world (docs/learning.md: uniform goals, humans keep their whole space from the robot
// and walk on from their goals):
constexpr uint64_t kGoldenLarge = 0x640dc0d223763dacull;  // circle_crossing_he, 99 humans (grid + pool), seed 7
constexpr uint64_t kGoldenSmall = 0x03b9eac756049867ull;  // circle_crossing_he, 7 humans (brute force), seed 7
// The calibrated world before it (humans keep half their space from the robot): unchanged by
// the recorded scenes' additions to the step.
constexpr uint64_t kGoldenLargeHalfSpace = 0xdaf69c37973d5db7ull;
constexpr uint64_t kGoldenSmallHalfSpace = 0x14dc01754b56a60full;
// SPEC's first defaults (antipodal goals, the whole space, standing at the goal): the positions
// and velocities of the constants before the world options (0x9e72e940e8bb0cd2 and
// 0x026d7b792e8c18ac, which did not hash World::legs).
constexpr uint64_t kGoldenLargeFirstDefaults = 0x889a695e66e2dd52ull;
constexpr uint64_t kGoldenSmallFirstDefaults = 0x0016a878080b6eacull;

ScenarioSpec first_defaults(ScenarioSpec spec) {
  std::get<CircleCrossing>(spec.kind).goals = CircleGoals::kAntipodal;
  spec.sim.human_robot_space = 1.0;
  spec.sim.human_at_goal = HumanAtGoal::kStop;
  return spec;
}

TEST(Determinism, HalfSpaceWorldKeepsItsHashes) {
  ScenarioSpec large = resolve_scenario("circle_crossing_he", 99);
  ScenarioSpec small = resolve_scenario("circle_crossing_he", 7);
  large.sim.human_robot_space = small.sim.human_robot_space = 0.5;
  ThreadPool two(2);
  EXPECT_EQ(hash_after_200_steps(make_scene(large, 7), &two), kGoldenLargeHalfSpace);
  EXPECT_EQ(hash_after_200_steps(make_scene(small, 7), nullptr), kGoldenSmallHalfSpace);
}

TEST(Determinism, FirstDefaultsKeepTheirHashes) {
  const Scene large = make_scene(first_defaults(resolve_scenario("circle_crossing_he", 99)), 7);
  const Scene small = make_scene(first_defaults(resolve_scenario("circle_crossing_he", 7)), 7);
  ThreadPool two(2);
  EXPECT_EQ(hash_after_200_steps(large, &two), kGoldenLargeFirstDefaults);
  EXPECT_EQ(hash_after_200_steps(small, nullptr), kGoldenSmallFirstDefaults);
}

TEST(Determinism, LargeCrowdSameHashForAnyThreadCount) {
  const Scene scene = make_scene(resolve_scenario("circle_crossing_he", 99), 7);
  ASSERT_TRUE(uses_grid(scene));
  ThreadPool one(1), two(2);
  const uint64_t h0 = hash_after_200_steps(scene, nullptr);
  const uint64_t h1 = hash_after_200_steps(scene, &one);
  const uint64_t h2 = hash_after_200_steps(scene, &two);
  std::printf("large crowd hash 0x%016llx\n", static_cast<unsigned long long>(h2));
  EXPECT_EQ(h0, h1);
  EXPECT_EQ(h1, h2);
  EXPECT_EQ(h2, kGoldenLarge);
}

TEST(Determinism, SmallCrowdSameHashForAnyThreadCount) {
  const Scene scene = make_scene(resolve_scenario("circle_crossing_he", 7), 7);
  ASSERT_FALSE(uses_grid(scene));
  ThreadPool one(1), two(2);
  const uint64_t h1 = hash_after_200_steps(scene, &one);
  const uint64_t h2 = hash_after_200_steps(scene, &two);
  std::printf("small crowd hash 0x%016llx\n", static_cast<unsigned long long>(h2));
  EXPECT_EQ(h1, h2);
  EXPECT_EQ(h2, kGoldenSmall);
}

TEST(Determinism, HashSeesEveryField) {
  const Scene scene = make_scene(resolve_scenario("circle_crossing_he", 3), 1);
  const World w = initial_world(scene);
  const uint64_t h = hash_world(w);
  World a = w;
  a.pos[2].y = std::nextafter(a.pos[2].y, 1e9);
  EXPECT_NE(hash_world(a), h);
  a = w;
  a.at_goal[3] = 1;
  EXPECT_NE(hash_world(a), h);
  a = w;
  a.legs[2] = 1;
  EXPECT_NE(hash_world(a), h);
  a = w;
  a.robot_heading += 1e-12;
  EXPECT_NE(hash_world(a), h);
  EXPECT_EQ(hash_world(World(w)), h);
}

}  // namespace
}  // namespace sinav
