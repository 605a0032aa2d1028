// What the figures and the HTML replay both draw (src/viz/scene_draw.cc): the robot's last active
// step, the disc instants, the drawn heading and the contact point of a violation.
#include "viz/scene_draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "viz/viz_fixtures.h"

namespace sinav::viz {
namespace {

TEST(SceneDraw, RobotLastStepIsItsLastActiveStep) {
  const EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1);
  int active = 0;
  for (const RecordedStep& s : rec.steps) active += s.robot_active ? 1 : 0;
  const int last = static_cast<int>(rec.steps.size()) - 1;
  ASSERT_LT(active, last + 1) << "the humans walk on after the robot";
  EXPECT_EQ(robot_last_step(rec, last), active - 1);
  EXPECT_EQ(robot_last_step(rec, 3), 3);
}

TEST(SceneDraw, DiscStepsFallOnEveryIntervalAndTheLastStep) {
  const EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1);
  const double dt = rec.scene.config.dt;
  const int last = 37;
  const std::vector<int> steps = disc_steps(rec, 1.0, last);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps.front(), 0);
  EXPECT_EQ(steps.back(), last);
  for (size_t i = 1; i + 1 < steps.size(); ++i) {
    EXPECT_NEAR(rec.steps[steps[i]].world.time, static_cast<double>(i), dt / 2) << i;
  }
  EXPECT_TRUE(disc_steps(rec, 1.0, -1).empty());
}

TEST(SceneDraw, HeadingIsTheStateOrTheDirectionOfMotion) {
  EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1);
  World w = rec.steps[5].world;
  w.robot_heading = 0.7;
  rec.scene.config.kinematics = Kinematics::kUnicycle;
  EXPECT_EQ(robot_heading(rec, w), 0.7);
  rec.scene.config.kinematics = Kinematics::kHolonomic;
  w.vel[0] = {0.0, -2.0};
  EXPECT_DOUBLE_EQ(robot_heading(rec, w), -M_PI / 2);
  w.vel[0] = {0.0, 0.0};  // standing: towards the goal
  const Vec2 g = rec.scene.agents[0].goal - w.pos[0];
  EXPECT_DOUBLE_EQ(robot_heading(rec, w), std::atan2(g.y, g.x));
}

TEST(SceneDraw, ContactPointIsMidwayBetweenTheSurfaces) {
  EpisodeRecord rec = test::record_episode("passing_prox", BaselinePolicy::kOrca, 1);
  rec.scene.agents[0].radius = 0.3;
  rec.scene.agents[1].radius = 0.3;
  World w = rec.steps[0].world;
  w.pos[0] = {0.0, 0.0};
  w.pos[1] = {2.0, 0.0};  // surfaces at 0.3 and 1.7
  Vec2 c = contact_point(rec, w, 1);
  EXPECT_DOUBLE_EQ(c.x, 1.0);
  EXPECT_DOUBLE_EQ(c.y, 0.0);
  w.pos[1] = {0.0, 0.4};  // overlapping: on the robot's surface
  c = contact_point(rec, w, 1);
  EXPECT_DOUBLE_EQ(c.y, 0.3);
  w.pos[1] = w.pos[0];  // coincident: the robot's centre
  c = contact_point(rec, w, 1);
  EXPECT_EQ(c, w.pos[0]);
}

}  // namespace
}  // namespace sinav::viz
