// The events of a step (src/sim/events.cc), the one computation rewards, termination and metrics
// share: a collision is also a violation, human-human violations count ordered pairs by the
// owner's personal space, the goal is reached within its tolerance.
#include "sinav/sim/events.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"

namespace sinav {
namespace {

// The robot at the origin and humans at the given x on the axis (radius 0.3 m each).
struct Line {
  Scene scene;
  World world;
  Line(std::initializer_list<double> xs, std::initializer_list<double> r_prox) {
    scene.agents.push_back(test::agent({0, 0}, {5, 5}));
    auto rp = r_prox.begin();
    for (double x : xs) scene.agents.push_back(test::agent({x, 0}, {x, 9}, 1.0, 0.5, *rp++));
    world = initial_world(scene);
  }
};

TEST(Events, CollisionIsAViolationAndTheClosestSurfaceIsKept) {
  // Surfaces from the robot: 0.4 m (inside r_prox 0.5), 1.4 m (outside 0.5), -0.1 m (touching).
  Line l({1.0, 2.0, -0.5}, {0.5, 0.5, 0.0});
  StepEvents e;
  compute_events(l.scene, l.world, &e);
  EXPECT_EQ(e.robot_violations, std::vector<int>({1, 3}));
  EXPECT_EQ(e.robot_collisions, std::vector<int>({3}));
  EXPECT_TRUE(e.robot_collided());
  EXPECT_NEAR(e.min_robot_surface, -0.1, 1e-12);
  EXPECT_FALSE(e.robot_at_goal);
}

TEST(Events, HumanPairsCountByTheOwnersPersonalSpace) {
  // Humans 1 and 2 are 0.4 m apart (surface to surface): 1 has r_prox 0.5 (violated), 2 has 0.2.
  Line l({10.0, 11.0}, {0.5, 0.2});
  StepEvents e;
  compute_events(l.scene, l.world, &e);
  EXPECT_EQ(e.human_violations, 1);
  EXPECT_EQ(e.human_collisions, 0);
  l.world.pos[2] = {10.5, 0.0};  // overlapping: a collision, and both spaces violated
  compute_events(l.scene, l.world, &e);
  EXPECT_EQ(e.human_collisions, 1);
  EXPECT_EQ(e.human_violations, 2);
  EXPECT_TRUE(e.robot_violations.empty());
}

TEST(Events, GoalWithinTheToleranceAndClearResets) {
  Line l({10.0}, {0.0});
  l.world.pos[0] = l.scene.agents[0].goal + Vec2{l.scene.config.goal_tolerance * 0.99, 0.0};
  StepEvents e;
  compute_events(l.scene, l.world, &e);
  EXPECT_TRUE(e.robot_at_goal);
  l.world.pos[0] = l.scene.agents[0].goal + Vec2{0.0, l.scene.config.goal_tolerance * 1.01};
  compute_events(l.scene, l.world, &e);
  EXPECT_FALSE(e.robot_at_goal);
  e.robot_violations = {1};
  e.clear();
  EXPECT_TRUE(e.robot_violations.empty());
  EXPECT_TRUE(std::isinf(e.min_robot_surface));
}

// An entry is a violation of a human whose space the robot was not inside at the previous step:
// one per intrusion however long it lasts, and a new one after the robot left and came back.
TEST(Events, EntriesCountEachIntrusionOnce) {
  Line l({3.0, -3.0}, {0.5, 0.5});  // surfaces 2.4 m: outside both spaces
  StepEvents e;
  int entries = 0, violations = 0;
  // The robot's x over the steps: into human 1's space (surface < 0.5 when x > 2.1), stays, leaves,
  // comes back, then jumps straight into human 2's space.
  for (double x : {0.0, 2.2, 2.3, 2.2, 1.0, 2.4, -2.2}) {
    l.world.pos[0] = {x, 0.0};
    compute_events(l.scene, l.world, &e);
    entries += static_cast<int>(e.robot_entries.size());
    violations += static_cast<int>(e.robot_violations.size());
    for (int i : e.robot_entries) {  // every entry is also a violation of that step
      EXPECT_NE(std::find(e.robot_violations.begin(), e.robot_violations.end(), i),
                e.robot_violations.end());
    }
  }
  EXPECT_EQ(violations, 5);  // x = 2.2, 2.3, 2.2 and 2.4 into human 1; -2.2 into human 2
  EXPECT_EQ(entries, 3);     // 2.2 (first), 2.4 (after leaving), -2.2 (human 2)
  EXPECT_EQ(e.robot_entries, std::vector<int>({2}));
  EXPECT_EQ(e.robot_surface.size(), 3u);
  EXPECT_NEAR(e.robot_surface[2], 3.0 - 2.2 - 0.6, 1e-12);
  EXPECT_NEAR(e.robot_surface_before[1], 2.4 - 3.0 + 3.0 - 0.6 - 1.8, 1e-12);  // x = 2.4: 0.0 m
}

// At an episode's start (clear) nobody was inside: a robot that starts inside a space enters it
// at its first step. The SA robot's own space uses the same rule with its own radius.
TEST(Events, ClearStartsWithEveryoneOutsideAndEnteredTakesAnyRadius) {
  Line l({1.0}, {0.5});  // surface 0.4 m: inside 0.5 from the start
  StepEvents e;
  compute_events(l.scene, l.world, &e);
  EXPECT_EQ(e.robot_entries, std::vector<int>({1}));
  compute_events(l.scene, l.world, &e);
  EXPECT_TRUE(e.robot_entries.empty());
  EXPECT_FALSE(e.robot_entered(1, 0.5));
  e.clear();
  compute_events(l.scene, l.world, &e);
  EXPECT_EQ(e.robot_entries, std::vector<int>({1}));
  // r_0prox = 0.2: the robot (surface 0.4) is outside; at surface 0.1 it enters, once.
  EXPECT_FALSE(e.robot_entered(1, 0.2));
  l.world.pos[0] = {0.3, 0.0};
  compute_events(l.scene, l.world, &e);
  EXPECT_TRUE(e.robot_entered(1, 0.2));
  compute_events(l.scene, l.world, &e);
  EXPECT_FALSE(e.robot_entered(1, 0.2));
}

}  // namespace
}  // namespace sinav
