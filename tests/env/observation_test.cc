#include "sinav/env/observation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"

namespace sinav {
namespace {

using test::agent;
using test::scene_of;

TEST(ObservationLayout, RowSizes) {
  ObservationConfig k15;
  k15.history = 15;
  EXPECT_EQ(k15.row_size(), 88);  // 6 + 2 + 5 * 16, the paper's 88
  ObservationConfig k0;
  k0.history = 0;
  EXPECT_EQ(k0.row_size(), 13);   // 6 + 2 + 5
  k0.max_humans = 7;
  EXPECT_EQ(k0.obs_size(), 7 * 13);
}

// Robot at the origin heading 0.3 rad at (0.5, 0) m/s, goal (3, 4); human A at (2, 0) moving
// (0, -0.5), human B at (0, 1) standing.
struct Hand {
  Scene scene = scene_of({agent({0, 0}, {3, 4}), agent({2, 0}, {2, -5}, 0.5, 0.5, 0.4),
                          agent({0, 1}, {0, 1})});
  World world = initial_world(scene);
  Hand() {
    scene.agents[2].radius = 0.25;
    world.robot_heading = 0.3;
    world.vel[0] = {0.5, 0.0};
    world.vel[1] = {0.0, -0.5};
  }
};

TEST(Observation, ValuesForHandPlacedWorld) {
  Hand h;
  ObservationConfig cfg;
  cfg.frame = ObservationFrame::kWorld;  // the values below are world-frame
  cfg.history = 0;
  cfg.max_humans = 2;
  ObservationBuilder b(cfg);
  b.reset(h.scene, h.world);
  std::vector<float> obs(cfg.obs_size()), mask(2);
  b.write(h.scene, h.world, obs.data(), mask.data());
  // Row 0: the farther human A (d = 2); row 1: the closest, B (d = 1).
  const std::vector<float> row_a = {5, 3, 4, 0.3f, 1.0f, 0.3f, 0.3f, 0.6f, 2, -2, 0, 0.5f, 0.5f};
  const std::vector<float> row_b = {5, 3, 4, 0.3f, 1.0f, 0.3f, 0.25f, 0.55f, 1, 0, -1, 0.5f, 0};
  for (int k = 0; k < 13; ++k) {
    EXPECT_FLOAT_EQ(obs[k], row_a[k]) << "row A index " << k;
    EXPECT_FLOAT_EQ(obs[13 + k], row_b[k]) << "row B index " << k;
  }
  EXPECT_EQ(mask[0], 1.0f);
  EXPECT_EQ(mask[1], 1.0f);
}

TEST(Observation, TheCuesBeyondThePaperAddTheirValues) {
  Hand h;
  ObservationConfig cfg;
  cfg.frame = ObservationFrame::kWorld;
  cfg.history = 1;
  cfg.max_humans = 3;
  cfg.reveal_r_prox = true;
  cfg.neighbour_gap = true;
  EXPECT_EQ(cfg.row_size(), 6 + 3 + 6 * 2);
  EXPECT_EQ(observation_cues(cfg), "r_prox,neighbour_gap");
  ObservationBuilder b(cfg);
  b.reset(h.scene, h.world);
  std::vector<float> obs(cfg.obs_size()), mask(3);
  b.write(h.scene, h.world, obs.data(), mask.data());
  const int row = cfg.row_size();
  // Row 0 is padding; row 1 human A (r_prox 0.4), row 2 human B (r_prox 0).
  const float gap = static_cast<float>(std::sqrt(5.0) - 0.3 - 0.25);  // A-B, surface
  const float* a = &obs[1 * row];
  EXPECT_FLOAT_EQ(a[8], 0.4f);  // the hidden space after r_i, r_i + r_0
  EXPECT_FLOAT_EQ(a[9], 2.0f);  // then the temporal part: d
  EXPECT_FLOAT_EQ(a[14], gap);  // its sixth value: the gap to the nearest other human
  EXPECT_FLOAT_EQ(a[20], gap);  // and in the history slot
  EXPECT_FLOAT_EQ(obs[2 * row + 8], 0.0f);
  std::vector<float> targets(3, -1.0f);
  b.write_row_r_prox(h.scene, h.world, targets.data());
  EXPECT_EQ(targets, (std::vector<float>{0.0f, 0.4f, 0.0f}));
  // Alone, a human's gap is the cap.
  Scene one = scene_of({agent({0, 0}, {3, 4}), agent({2, 0}, {2, -5})});
  const World w1 = initial_world(one);
  b.reset(one, w1);
  b.write(one, w1, obs.data(), mask.data());
  EXPECT_FLOAT_EQ(obs[2 * row + 14], static_cast<float>(ObservationConfig::kNeighbourGapCap));

  ObservationConfig parsed;
  set_observation_cues("neighbour_gap", &parsed);
  EXPECT_TRUE(parsed.neighbour_gap);
  EXPECT_FALSE(parsed.reveal_r_prox);
  EXPECT_THROW(set_observation_cues("r_prox,velocity", &parsed), std::invalid_argument);
}

TEST(Observation, PaddingRowsComeFirstAndAreMasked) {
  Hand h;
  ObservationConfig cfg;
  cfg.frame = ObservationFrame::kWorld;  // the values below are world-frame
  cfg.history = 2;
  cfg.max_humans = 5;
  ObservationBuilder b(cfg);
  b.reset(h.scene, h.world);
  std::vector<float> obs(cfg.obs_size(), -7.0f), mask(5, -7.0f);
  b.write(h.scene, h.world, obs.data(), mask.data());
  const int row = cfg.row_size();
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(mask[r], 0.0f);
    // The robot part is there (o_0 in every row); the human part is zero.
    for (int k = 0; k < 6; ++k) EXPECT_EQ(obs[r * row + k], obs[4 * row + k]) << "index " << k;
    for (int k = 6; k < row; ++k) EXPECT_EQ(obs[r * row + k], 0.0f);
  }
  EXPECT_FLOAT_EQ(obs[0], 5.0f);  // d_g
  EXPECT_EQ(mask[3], 1.0f);
  EXPECT_EQ(mask[4], 1.0f);
  EXPECT_FLOAT_EQ(obs[4 * row + 8], 1.0f);  // the last row is the closest human (d = 1)
}

TEST(Observation, KeepsTheClosestWhenThereAreMoreHumansThanRows) {
  Hand h;
  ObservationConfig cfg;
  cfg.frame = ObservationFrame::kWorld;  // the values below are world-frame
  cfg.history = 0;
  cfg.max_humans = 1;
  ObservationBuilder b(cfg);
  b.reset(h.scene, h.world);
  std::vector<float> obs(cfg.obs_size()), mask(1);
  b.write(h.scene, h.world, obs.data(), mask.data());
  EXPECT_FLOAT_EQ(obs[8], 1.0f);  // B, the closest
}

TEST(Observation, HistoryStartsFilledAndShiftsNewestFirst) {
  Hand h;
  ObservationConfig cfg;
  cfg.frame = ObservationFrame::kWorld;  // the values below are world-frame
  cfg.history = 3;
  cfg.max_humans = 2;
  ObservationBuilder b(cfg);
  b.reset(h.scene, h.world);
  const int row = cfg.row_size();
  std::vector<float> obs(cfg.obs_size()), mask(2);
  b.write(h.scene, h.world, obs.data(), mask.data());
  const float* t = &obs[row + 8];  // closest human's temporal block
  for (int j = 1; j <= 3; ++j) {
    for (int k = 0; k < 5; ++k) EXPECT_EQ(t[5 * j + k], t[k]) << "slot " << j;
  }
  // Move human B away step by step; its distance sequence must appear newest first.
  std::vector<float> d_seen;
  for (int step = 1; step <= 4; ++step) {
    h.world.pos[2] = {0.0, 1.0 + 0.1 * step};
    b.update(h.scene, h.world);
    b.write(h.scene, h.world, obs.data(), mask.data());
    d_seen.push_back(obs[row + 8]);
  }
  const float* latest = &obs[row + 8];
  EXPECT_FLOAT_EQ(latest[0], 1.4f);   // t
  EXPECT_FLOAT_EQ(latest[5], 1.3f);   // t-1
  EXPECT_FLOAT_EQ(latest[10], 1.2f);  // t-2
  EXPECT_FLOAT_EQ(latest[15], 1.1f);  // t-3: the initial 1.0 has left the window
  EXPECT_FLOAT_EQ(d_seen[0], 1.1f);
}

TEST(Observation, HeadingFrameRotatesVectorsButNotDistances) {
  Hand h;
  ObservationConfig world_cfg, ego_cfg;
  world_cfg.frame = ObservationFrame::kWorld;
  world_cfg.history = ego_cfg.history = 0;
  world_cfg.max_humans = ego_cfg.max_humans = 2;
  ego_cfg.frame = ObservationFrame::kHeading;
  ObservationBuilder bw(world_cfg), be(ego_cfg);
  bw.reset(h.scene, h.world);
  be.reset(h.scene, h.world);
  std::vector<float> ow(26), oe(26), m(2);
  bw.write(h.scene, h.world, ow.data(), m.data());
  be.write(h.scene, h.world, oe.data(), m.data());
  EXPECT_FLOAT_EQ(oe[0], ow[0]);  // d_g
  EXPECT_FLOAT_EQ(oe[3], ow[3]);  // theta: the world heading in this frame
  EXPECT_FLOAT_EQ(oe[8], ow[8]);  // d
  const Vec2 g = rotated({ow[1], ow[2]}, -0.3);
  EXPECT_NEAR(oe[1], g.x, 1e-5);
  EXPECT_NEAR(oe[2], g.y, 1e-5);
}

TEST(Observation, GoalFramePutsTheGoalOnTheXAxis) {
  Hand h;  // goal (3, 4): direction atan2(4, 3), heading 0.3
  ObservationConfig world_cfg, goal_cfg;
  world_cfg.frame = ObservationFrame::kWorld;
  world_cfg.history = goal_cfg.history = 0;
  world_cfg.max_humans = goal_cfg.max_humans = 2;
  goal_cfg.frame = ObservationFrame::kGoal;
  ObservationBuilder bw(world_cfg), bg(goal_cfg);
  bw.reset(h.scene, h.world);
  bg.reset(h.scene, h.world);
  std::vector<float> ow(26), og(26), m(2);
  bw.write(h.scene, h.world, ow.data(), m.data());
  bg.write(h.scene, h.world, og.data(), m.data());
  const double goal_angle = std::atan2(4.0, 3.0);
  for (int r = 0; r < 2; ++r) {
    const float* w = &ow[13 * r];
    const float* g = &og[13 * r];
    EXPECT_FLOAT_EQ(g[0], 5.0f);                  // d_g
    EXPECT_NEAR(g[1], 5.0, 1e-5);                 // dp_g = (d_g, 0)
    EXPECT_NEAR(g[2], 0.0, 1e-5);
    EXPECT_NEAR(g[3], 0.3 - goal_angle, 1e-6);    // heading relative to the goal direction
    EXPECT_FLOAT_EQ(g[8], w[8]);                  // d unchanged
    const Vec2 dp = rotated({w[9], w[10]}, -goal_angle), dv = rotated({w[11], w[12]}, -goal_angle);
    EXPECT_NEAR(g[9], dp.x, 1e-5);
    EXPECT_NEAR(g[10], dp.y, 1e-5);
    EXPECT_NEAR(g[11], dv.x, 1e-5);
    EXPECT_NEAR(g[12], dv.y, 1e-5);
  }
}

// Every temporal part of a row, the old ones included, is written in the frame of the current
// step: a human standing still while the robot turns in place keeps one relative position in the
// world, so in the heading frame all history slots agree with each other (and rotate with the
// robot), and in the goal frame (the goal does not move) they agree with the world's.
TEST(Observation, HistoryIsRotatedWithTheCurrentFrame) {
  for (ObservationFrame frame : {ObservationFrame::kHeading, ObservationFrame::kGoal}) {
    Hand h;
    h.world.vel[0] = {0.0, 0.0};
    h.world.vel[1] = {0.0, 0.0};
    ObservationConfig cfg;
    cfg.history = 3;
    cfg.max_humans = 2;
    cfg.frame = frame;
    ObservationBuilder b(cfg);
    b.reset(h.scene, h.world);
    std::vector<float> obs(cfg.obs_size()), mask(2);
    for (int t = 0; t < 5; ++t) {
      h.world.robot_heading += 0.4;  // turns in place
      b.update(h.scene, h.world);
    }
    b.write(h.scene, h.world, obs.data(), mask.data());
    const int row = cfg.row_size();
    const float* human_a = &obs[8];  // row 0: A at (2, 0), dp = (-2, 0) in the world
    const double angle =
        frame == ObservationFrame::kHeading ? h.world.robot_heading : std::atan2(4.0, 3.0);
    const Vec2 expected = rotated({-2.0, 0.0}, -angle);
    for (int j = 0; j <= cfg.history; ++j) {
      EXPECT_NEAR(human_a[5 * j + 1], expected.x, 1e-5) << observation_frame_name(frame) << " t-" << j;
      EXPECT_NEAR(human_a[5 * j + 2], expected.y, 1e-5) << observation_frame_name(frame) << " t-" << j;
    }
    EXPECT_EQ(row, 6 + 2 + 5 * 4);
  }
}

}  // namespace
}  // namespace sinav
