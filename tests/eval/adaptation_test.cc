#include "sinav/eval/adaptation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "sinav/eval/adaptation_report.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

using test::agent;

TEST(FitLine, RecoversALineAndItsFit) {
  const LineFit exact = fit_line({0.0, 0.2, 0.4, 0.8}, {1.0, 1.4, 1.8, 2.6});
  EXPECT_NEAR(exact.slope, 2.0, 1e-12);
  EXPECT_NEAR(exact.intercept, 1.0, 1e-12);
  EXPECT_NEAR(exact.r2, 1.0, 1e-12);
  EXPECT_EQ(exact.n, 4);
  const LineFit noisy = fit_line({0.0, 0.0, 1.0, 1.0}, {0.0, 1.0, 1.0, 2.0});
  EXPECT_NEAR(noisy.slope, 1.0, 1e-12);
  EXPECT_NEAR(noisy.r2, 0.5, 1e-12);  // half the spread of y is explained by x
}

TEST(FitLine, AConstantClearanceHasNoSlopeAndExplainsNothing) {
  const LineFit bubble = fit_line({0.0, 0.4, 0.8}, {0.9, 0.9, 0.9});
  EXPECT_EQ(bubble.slope, 0.0);
  EXPECT_EQ(bubble.r2, 0.0);
  EXPECT_NEAR(bubble.intercept, 0.9, 1e-12);
  const LineFit one_x = fit_line({0.4, 0.4}, {0.1, 0.7});
  EXPECT_EQ(one_x.slope, 0.0);
  EXPECT_THROW(fit_line({0.0}, {}), std::invalid_argument);
}

// Whether the segment from p to q keeps at least `radius` from c.
bool segment_clear(Vec2 p, Vec2 q, Vec2 c, double radius) {
  const Vec2 d = q - p;
  const double t = std::clamp(dot(c - p, d) / std::max(abs_sq(d), 1e-12), 0.0, 1.0);
  return norm(p + t * d - c) >= radius - 1e-9;
}

// A holonomic robot that goes around human 1 on its left, keeping the surface distance
// `space(r_prox of human 1)` from it: straight to the goal when the way is clear, else along
// the tangent to (or the circle of) the kept distance.
RobotPolicy keeper(std::function<double(double)> space) {
  RobotPolicy p;
  p.name = "keeper";
  p.act = [space](const Env& env, const float*, const float*, float* action) {
    const Scene& scene = env.scene();
    const World& w = env.world();
    const Vec2 pos = w.pos[0], goal = scene.agents[0].goal, c = w.pos[1];
    const double keep =
        scene.agents[0].radius + scene.agents[1].radius + space(scene.agents[1].r_prox) + 1e-3;
    Vec2 dir;
    if (segment_clear(pos, goal, c, keep)) {
      dir = goal - pos;
    } else if (norm(pos - c) <= keep) {  // on the circle: along it, toward the goal
      const Vec2 d = pos - c;
      dir = Vec2{d.y, -d.x};
      if (dot(dir, goal - pos) < 0.0) dir = -dir;
      dir = dir + 0.01 * d;  // outward a little, so rounding never takes it inside
    } else {  // toward the left tangent point
      const Vec2 to_c = c - pos;
      const double a = std::asin(keep / norm(to_c));
      dir = Vec2{std::cos(a) * to_c.x - std::sin(a) * to_c.y,
                 std::sin(a) * to_c.x + std::cos(a) * to_c.y};
    }
    const Vec2 desired = scene.agents[0].v_pref * dir / norm(dir);
    const Vec2 a = action_toward(scene, w, desired);
    action[0] = static_cast<float>(a.x);
    action[1] = static_cast<float>(a.y);
  };
  return p;
}

// Two people who stand still (they cannot give way), the first on the robot's line, the second
// far off it; the robot walks 10 m past them.
AdaptationFamily standing_pair(ClearanceMeasure measure) {
  FileScenario file;
  file.agents = {agent({-5.0, 0.0}, {5.0, 0.0}), agent({0.0, 0.0}, {0.0, 0.0}),
                 agent({0.0, -4.0}, {0.0, -4.0})};
  file.agents[1].policy = file.agents[2].policy = HumanPolicy::kStatic;
  ScenarioSpec spec;
  spec.name = "hand_built";
  spec.kind = file;
  spec.sim.kinematics = Kinematics::kHolonomic;
  return {"hand_built", spec, measure, PassedHumans::kNearest, true};
}

TEST(Adaptation, ARobotThatKeepsExactlyEachSpaceHasSlopeOne) {
  const AdaptationOptions options;
  for (ClearanceMeasure measure :
       {ClearanceMeasure::kClosest, ClearanceMeasure::kDeviation, ClearanceMeasure::kFromStart}) {
    const AdaptationResult r = evaluate_adaptation(
        {standing_pair(measure)}, keeper([](double r_prox) { return r_prox; }), options);
    ASSERT_EQ(r.families.size(), 1u);
    const AdaptationFamilyResult& f = r.families[0];
    EXPECT_EQ(f.episodes, 25);  // every pair of the 5-value grid
    EXPECT_EQ(f.fit.n, 25);     // one sample per episode: the nearer person
    // On the arc around the person every point is at the kept distance; the first one (the
    // tangent point from the start, 5 m away) counts, where the robot is R (1 - R^2 / 50) off its
    // line for a kept centre distance R: the deviation's slope is a little below 1.
    const bool deviation = measure == ClearanceMeasure::kDeviation;
    EXPECT_NEAR(f.fit.slope, deviation ? 0.93 : 1.0, 0.03);
    EXPECT_GT(f.fit.r2, 0.99);
    for (const AdaptationBin& b : f.bins) {
      EXPECT_EQ(b.humans, 5);
      EXPECT_EQ(b.entries, 0) << "r_prox " << b.r_prox;
      const double kept = b.r_prox + 0.6;  // the centre distance: the space and two radii
      const double expected = deviation ? kept * (1.0 - kept * kept / 50.0) : b.r_prox;
      EXPECT_NEAR(b.clearance, expected, 0.02) << "r_prox " << b.r_prox;
    }
  }
}

TEST(Adaptation, OneBubbleForEverybodyHasSlopeZeroAndEntersTheLargerSpaces) {
  const AdaptationResult r = evaluate_adaptation(
      {standing_pair(ClearanceMeasure::kClosest)}, keeper([](double) { return 0.3; }), {});
  const AdaptationFamilyResult& f = r.families[0];
  EXPECT_NEAR(f.fit.slope, 0.0, 0.01);
  EXPECT_NEAR(f.fit.intercept, 0.3, 0.03);
  for (const AdaptationBin& b : f.bins) {
    // Spaces up to the bubble are respected; each larger one is entered once.
    EXPECT_EQ(b.entries, b.r_prox > 0.31 ? 5 : 0) << "r_prox " << b.r_prox;
  }
}

TEST(Adaptation, MixedPairsGiveTheSecondHumanItsOwnSpace) {
  AdaptationFamily passing{"passing", named_scenario("passing_prox"), ClearanceMeasure::kClosest,
                           PassedHumans::kAll, true};
  AdaptationOptions options;
  options.grid = {0.0, 0.8};
  const AdaptationResult r =
      evaluate_adaptation({passing}, baseline_robot_policy(BaselinePolicy::kStraight), options);
  const AdaptationFamilyResult& f = r.families[0];
  ASSERT_EQ(f.samples.size(), 8u);  // 4 pairs, both humans each
  // Pairs in the order (0, 0), (0, 0.8), (0.8, 0), (0.8, 0.8); each pair's first human first.
  const double expected[8] = {0.0, 0.0, 0.0, 0.8, 0.8, 0.0, 0.8, 0.8};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(f.samples[k].r_prox, expected[k]) << k;
}

TEST(Adaptation, ItsJsonReadsBack) {
  AdaptationOptions options;
  options.grid = {0.0, 0.8};
  const AdaptationResult r = evaluate_adaptation(
      {standing_pair(ClearanceMeasure::kDeviation)}, keeper([](double r) { return r; }), options);
  const AdaptationResult back = adaptation_from_json(adaptation_json(r), "test");
  ASSERT_EQ(back.families.size(), 1u);
  EXPECT_EQ(back.policy, "keeper");
  EXPECT_EQ(back.families[0].measure, ClearanceMeasure::kDeviation);
  EXPECT_EQ(back.families[0].fit.slope, r.families[0].fit.slope);
  EXPECT_EQ(back.families[0].samples.size(), r.families[0].samples.size());
  EXPECT_EQ(back.families[0].bins[1].clearance, r.families[0].bins[1].clearance);
  EXPECT_THROW(adaptation_from_json("[1, 2]", "x.json"), std::invalid_argument);
}

}  // namespace
}  // namespace sinav
