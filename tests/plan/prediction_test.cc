// How the planners foresee people (include/sinav/plan/prediction.h): at their current velocity,
// with a clearance that grows with the time ahead, and room to walk any way for someone who has
// just appeared.
#include "sinav/plan/prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "fixtures.h"
#include "sinav/env/episode.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

// A recorded person has no velocity at the step it appears (the sim's is zero until its first
// step in the scene): the prediction keeps a clearance that grows as fast as a walker, for that
// step only; a step later it walks at its velocity with the usual clearance.
TEST(Prediction, GivesSomeoneWhoJustAppearedRoomToWalkAnyWay) {
  Scene scene = test::head_on_walker(Kinematics::kUnicycle);
  scene.tracks[1].first_step = 5;
  SimWorkspace ws;
  World world = initial_world(scene);
  const RobotMotion stand = robot_motion_from_action(scene, world, {-1.0, 0.0});
  Vec2 at;
  double clearance = 0.0;
  while (world.step < 5) {
    EXPECT_FALSE(predict_person(scene, world, 1, 1, 0.0, &at, &clearance));
    step_world(scene, world, stand, ws);
  }
  const int64_t k = predict_horizon_steps(scene);
  const double seconds = static_cast<double>(k) * scene.config.dt;
  ASSERT_TRUE(predict_person(scene, world, 1, k, 0.0, &at, &clearance));
  EXPECT_EQ(world.vel[1], Vec2{});
  EXPECT_EQ(at, scene.tracks[1].pos[0]);
  EXPECT_NEAR(clearance, kPlanClearance + kUnseenWalkerSpeed * seconds, 1e-12);
  step_world(scene, world, stand, ws);
  ASSERT_TRUE(predict_person(scene, world, 1, k, kPredictClearanceGrowth, &at, &clearance));
  EXPECT_NEAR(world.vel[1].x, -1.25, 1e-9);
  EXPECT_NEAR(at.x, scene.tracks[1].pos[1].x - 1.25 * seconds, 1e-9);
  EXPECT_NEAR(clearance, kPlanClearance + kPredictClearanceGrowth * seconds, 1e-12);
}

}  // namespace
}  // namespace sinav
