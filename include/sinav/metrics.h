// The paper's Table II metrics (SPEC §8): per-episode values and their aggregation.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sinav/episode.h"

namespace sinav {

// Path length over the straight-line distance |goal - start| (>= 1 for a path that ends at the goal).
double distance_ratio(double path_length, Vec2 start, Vec2 goal);
// Time to goal over the ideal time |goal - start| / v_pref.
double time_ratio(double time_to_goal, Vec2 start, Vec2 goal, double v_pref);

constexpr double kNoHumans = std::numeric_limits<double>::infinity();

// One evaluated episode: the robot's ledger (end, steps, robot_time, proxemic_violations,
// human_return while the robot is active; the human-human counts over the whole run, including
// the humans' walk after the robot's success) and what the evaluator adds.
struct EpisodeMetrics : EpisodeLedger {
  uint64_t seed = 0;
  double robot_distance_ratio = -1.0;  // -1 unless the robot succeeded
  double robot_time_ratio = -1.0;
  std::vector<double> human_distance_ratios;  // humans that reached their goals
  std::vector<double> human_time_ratios;
  int humans = 0;
  int humans_arrived = 0;
  double closest_approach = kNoHumans;  // m, smallest robot-human surface distance while the
                                        // robot is active (kNoHumans in a scene without humans)
};

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (numpy's default); 0 for fewer than 2 values
  int count = 0;
};
MeanStd mean_std(const std::vector<double>& values);

struct ScenarioMetrics {
  std::string scenario;
  std::string policy;
  int episodes = 0;
  int success = 0, collisions = 0, timeouts = 0;
  long long proxemic_violations = 0;  // human-steps inside a personal space
  long long proxemic_entries = 0;     // intrusions: each counted once (compares with the paper)
  MeanStd distance_ratio_robot, distance_ratio_human;
  MeanStd time_ratio_robot, time_ratio_human;
  MeanStd human_return;
  MeanStd closest_approach;  // m, over episodes with humans
  long long human_human_collisions = 0, human_human_violations = 0;
};

ScenarioMetrics aggregate(const std::string& scenario, const std::string& policy,
                          const std::vector<EpisodeMetrics>& episodes);

}  // namespace sinav
