// The planners' one escape (include/sinav/plan/escape.h): an action that stays clear is kept;
// otherwise the fan's action that stays clear longest, the closest to what the robot would do
// among equals.
#include "sinav/plan/escape.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

// The robot at the origin heading for (10, 0); one person `ahead` m along its way walking at it
// at `speed` m/s.
World walking_at_robot(const Scene& scene, double speed) {
  World w = initial_world(scene);
  w.vel[1] = {-speed, 0.0};
  return w;
}

Scene robot_and_person(double ahead, Kinematics kinematics) {
  Scene scene = test::scene_of({test::agent({0, 0}, {10, 0}), test::agent({ahead, 0}, {-10, 0})});
  scene.config.kinematics = kinematics;
  return scene;
}

TEST(Escape, KeepsAnActionThatStaysClear) {
  const Scene scene = robot_and_person(40.0, Kinematics::kUnicycle);
  const World world = walking_at_robot(scene, 1.0);
  int64_t work = 0;
  const Foresight f = foresee(scene, world, kEscapeHorizon, &work);
  EXPECT_EQ(f.steps, 10);
  EXPECT_TRUE(f.at[0].empty());  // 40 m away: nobody can come near within 2 s
  const Vec2 wanted{0.4, -0.2};
  EXPECT_EQ(most_clear_steps(scene, world, f, wanted, 1, &work), f.steps);
  EXPECT_EQ(escape_action(scene, world, f, wanted, &work), wanted);
  EXPECT_GT(work, 0);
}

// Someone 0.9 m ahead walking at the robot: driving at them is hit within a step; the
// escape stays clear longer than that, as long as any action of the fan does, and is the closest
// such action to driving at them.
TEST(Escape, TakesTheFanActionThatStaysClearLongest) {
  for (Kinematics kinematics : {Kinematics::kUnicycle, Kinematics::kHolonomic}) {
    const Scene scene = robot_and_person(0.9, kinematics);
    const World world = walking_at_robot(scene, 1.0);
    int64_t work = 0;
    const Foresight f = foresee(scene, world, kEscapeHorizon, &work);
    const Vec2 forward{1.0, 0.0};
    const int forward_steps = most_clear_steps(scene, world, f, forward, 1, &work);
    ASSERT_LT(forward_steps, f.steps);
    const Vec2 escape = escape_action(scene, world, f, forward, &work);
    const int escape_steps = most_clear_steps(scene, world, f, escape, 1, &work);
    EXPECT_GT(escape_steps, forward_steps);
    for (const Vec2& a : escape_fan()) {
      const int steps = most_clear_steps(scene, world, f, a, 1, &work);
      EXPECT_LE(steps, escape_steps);
      if (steps == escape_steps) EXPECT_GE(norm(a - forward), norm(escape - forward));
    }
  }
}

}  // namespace
}  // namespace sinav
