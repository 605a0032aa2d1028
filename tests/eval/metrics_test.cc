// Table II's metrics (src/eval/metrics.cc): the ratios and their aggregation over episodes.
#include "sinav/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinav {
namespace {

TEST(Metrics, RatiosAgainstTheStraightLineAndTheIdealTime) {
  EXPECT_DOUBLE_EQ(distance_ratio(10.0, {0, 0}, {6, 8}), 1.0);
  EXPECT_DOUBLE_EQ(distance_ratio(12.5, {0, 0}, {6, 8}), 1.25);
  EXPECT_DOUBLE_EQ(time_ratio(20.0, {0, 0}, {6, 8}, 0.5), 1.0);  // ideal: 10 m at 0.5 m/s
  EXPECT_DOUBLE_EQ(time_ratio(30.0, {0, 0}, {6, 8}, 0.5), 1.5);
}

TEST(Metrics, MeanStdIsThePopulationStd) {
  const MeanStd m = mean_std({1.0, 3.0});
  EXPECT_EQ(m.count, 2);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.std, 1.0);  // numpy's default (ddof 0), not the sample std sqrt(2)
  EXPECT_EQ(mean_std({}).count, 0);
  EXPECT_EQ(mean_std({4.0}).std, 0.0);
}

TEST(Metrics, AggregateCountsEndsAndAveragesOnlyWhatExists) {
  EpisodeMetrics ok;
  ok.end = EpisodeEnd::kSuccess;
  ok.robot_distance_ratio = 1.2;
  ok.robot_time_ratio = 1.1;
  ok.human_distance_ratios = {1.0, 1.5};
  ok.proxemic_violations = 3;
  ok.human_return = -1.0;
  ok.closest_approach = 0.5;
  ok.human_human_collisions = 1;
  EpisodeMetrics hit = ok;
  hit.end = EpisodeEnd::kCollision;
  hit.robot_distance_ratio = hit.robot_time_ratio = -1.0;  // not a success: no robot ratios
  hit.human_distance_ratios = {};
  hit.human_return = -3.0;
  hit.closest_approach = kNoHumans;  // a scene without humans: left out of the mean
  EpisodeMetrics late = ok;
  late.end = EpisodeEnd::kTimeout;
  late.robot_distance_ratio = late.robot_time_ratio = -1.0;
  const ScenarioMetrics s = aggregate("HO", "si", {ok, hit, late});
  EXPECT_EQ(s.episodes, 3);
  EXPECT_EQ(s.success, 1);
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.proxemic_violations, 9);
  EXPECT_EQ(s.human_human_collisions, 3);
  EXPECT_EQ(s.distance_ratio_robot.count, 1);
  EXPECT_DOUBLE_EQ(s.distance_ratio_robot.mean, 1.2);
  EXPECT_EQ(s.distance_ratio_human.count, 4);  // ok's and late's two humans each
  EXPECT_DOUBLE_EQ(s.distance_ratio_human.mean, 1.25);
  EXPECT_EQ(s.human_return.count, 3);
  EXPECT_NEAR(s.human_return.mean, -5.0 / 3.0, 1e-12);
  EXPECT_EQ(s.closest_approach.count, 2);
  EXPECT_DOUBLE_EQ(s.closest_approach.mean, 0.5);
}

}  // namespace
}  // namespace sinav
