// The robot's actions (src/sim/robot.cc): the unicycle and holonomic mappings of SPEC §3, their
// clipping, and action_toward as their inverse (what the baseline robots send).
#include "sinav/sim/robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fixtures.h"

namespace sinav {
namespace {

Scene robot_scene(Kinematics kinematics) {
  SimConfig cfg;
  cfg.kinematics = kinematics;
  return test::scene_of({test::agent({0, 0}, {5, 0}, 1.2)}, cfg);
}

TEST(RobotAction, UnicycleMapsSpeedAndTurnAndClips) {
  const Scene s = robot_scene(Kinematics::kUnicycle);
  World w = initial_world(s);
  w.robot_heading = 0.0;
  RobotMotion m = robot_motion_from_action(s, w, {1.0, 0.0});  // full speed ahead
  EXPECT_DOUBLE_EQ(m.velocity.x, 1.2);
  EXPECT_DOUBLE_EQ(m.velocity.y, 0.0);
  m = robot_motion_from_action(s, w, {-1.0, 1.0});  // stop, turn left as far as allowed
  EXPECT_DOUBLE_EQ(norm(m.velocity), 0.0);
  EXPECT_DOUBLE_EQ(m.heading, kMaxTurnPerStep);
  const RobotMotion clipped = robot_motion_from_action(s, w, {7.0, -9.0});
  const RobotMotion limit = robot_motion_from_action(s, w, {1.0, -1.0});
  EXPECT_EQ(clipped.velocity, limit.velocity);
  EXPECT_EQ(clipped.heading, limit.heading);
}

TEST(RobotAction, HolonomicSpeedIsCappedAtVPref) {
  const Scene s = robot_scene(Kinematics::kHolonomic);
  const World w = initial_world(s);
  const RobotMotion m = robot_motion_from_action(s, w, {1.0, 1.0});  // the corner: sqrt(2) v_pref
  EXPECT_NEAR(norm(m.velocity), 1.2, 1e-12);
  EXPECT_NEAR(m.heading, M_PI / 4, 1e-12);
}

TEST(RobotAction, ActionTowardReachesTheDesiredVelocityWhenItCan) {
  for (Kinematics k : {Kinematics::kUnicycle, Kinematics::kHolonomic}) {
    const Scene s = robot_scene(k);
    World w = initial_world(s);
    w.robot_heading = 0.1;
    // Within one step's turn and below v_pref: exactly reached.
    const Vec2 desired = Vec2{std::cos(0.2), std::sin(0.2)} * 0.8;
    const RobotMotion m = robot_motion_from_action(s, w, action_toward(s, w, desired));
    EXPECT_NEAR(m.velocity.x, desired.x, 1e-12);
    EXPECT_NEAR(m.velocity.y, desired.y, 1e-12);
  }
  // Behind a unicycle: it turns as far as it may and does not drive backwards.
  const Scene s = robot_scene(Kinematics::kUnicycle);
  const World w = initial_world(s);
  const RobotMotion m = robot_motion_from_action(s, w, action_toward(s, w, {-1.0, 0.0}));
  EXPECT_DOUBLE_EQ(std::abs(wrap_angle(m.heading - w.robot_heading)), kMaxTurnPerStep);
  EXPECT_GE(m.velocity.x * std::cos(m.heading) + m.velocity.y * std::sin(m.heading), 0.0);
}

TEST(BaselinePolicyNames, ParseTheNamesAndRejectOthers) {
  for (const std::string& name : baseline_policy_names().names()) {
    EXPECT_NO_THROW(baseline_policy_names().parse(name));
  }
  EXPECT_EQ(baseline_policy_names().parse("orca"), BaselinePolicy::kOrca);
  EXPECT_THROW(baseline_policy_names().parse("dwa"), std::invalid_argument);
}

}  // namespace
}  // namespace sinav
