// The events of a step (src/sim/events.cc), the one computation rewards, termination and metrics
// share: a collision is also a violation, human-human violations count ordered pairs by the
// owner's personal space, the goal is reached within its tolerance.
#include "sinav/events.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sinav
