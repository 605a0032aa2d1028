// The paper's Table II metrics (SPEC §8): per-episode values and their aggregation.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sinav/env/episode.h"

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
  bool hit_by_newcomer = false;  // the collision was with a recorded person who had been in the
                                 // scene for less than kNewcomerSeconds
  bool hit_on_appearance = false;  // ... at the very step that person appeared: unseen before it,
                                   // so no robot that sees only the present could avoid it
};

// A recorded person who appears within reach of the robot (coming out of a door, or annotated
// late) cannot be foreseen by a robot that sees only the present; collisions with people in the
// scene for less than this long are counted apart (docs/recorded.md).
constexpr double kNewcomerSeconds = 1.0;

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // population standard deviation (numpy's default); 0 for fewer than 2 values
  int count = 0;
};
MeanStd mean_std(const std::vector<double>& values);

// ScenarioMetrics' members, each once: (type, name). `sinav eval --json`, its reader, Python's
// evaluate() and the sweep report's reader are made from this list: a new metric touches this
// list, the aggregation that fills it, and its test.
#define SINAV_SCENARIO_METRICS_MEMBERS(X)                                               \
  X(std::string, scenario)                                                              \
  X(std::string, policy)                                                                \
  X(int, episodes)                                                                      \
  X(int, success)                                                                       \
  X(int, collisions)                                                                    \
  X(int, timeouts)                                                                      \
  X(int, collisions_with_newcomers) /* with a person there < kNewcomerSeconds */        \
  X(int, collisions_on_appearance)  /* at the step the person appeared */               \
  X(long long, proxemic_violations) /* human-steps inside a personal space */           \
  X(long long, proxemic_entries)    /* each intrusion once (compares with the paper) */ \
  X(MeanStd, distance_ratio_robot)                                                      \
  X(MeanStd, distance_ratio_human)                                                      \
  X(MeanStd, time_ratio_robot)                                                          \
  X(MeanStd, time_ratio_human)                                                          \
  X(MeanStd, human_return)                                                              \
  X(MeanStd, closest_approach) /* m, over episodes with humans */                       \
  X(long long, human_human_collisions)                                                  \
  X(long long, human_human_violations)

struct ScenarioMetrics {
#define SINAV_MEMBER(type, name) type name{};
  SINAV_SCENARIO_METRICS_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
};

// One episode's outputs, each once: (name, value of EpisodeMetrics `e`, decimals for a real). The
// per-episode CSV (`sinav eval --out`) and Python's episode dicts are made from this list.
#define SINAV_EPISODE_OUTPUTS(X)                                                    \
  X(seed, e.seed, 0)                                                                \
  X(end, episode_end_name(e.end), 0)                                                \
  X(steps, e.steps, 0)                                                              \
  X(robot_time, e.robot_time, 3)                                                    \
  X(distance_ratio_robot, e.robot_distance_ratio, 6) /* -1 unless a success */      \
  X(time_ratio_robot, e.robot_time_ratio, 6)                                        \
  X(humans, e.humans, 0)                                                            \
  X(humans_arrived, e.humans_arrived, 0)                                            \
  X(distance_ratio_human_mean, mean_or(e.human_distance_ratios, -1.0), 6)           \
  X(time_ratio_human_mean, mean_or(e.human_time_ratios, -1.0), 6)                   \
  X(proxemic_violations, e.proxemic_violations, 0)                                  \
  X(proxemic_entries, e.proxemic_entries, 0)                                        \
  X(human_return, e.human_return, 6)                                                \
  X(human_human_collisions, e.human_human_collisions, 0)                            \
  X(human_human_violations, e.human_human_violations, 0)                            \
  X(closest_approach, e.closest_approach, 6) /* m; inf in a scene without humans */ \
  X(hit_by_newcomer, e.hit_by_newcomer ? 1 : 0, 0)                                  \
  X(hit_on_appearance, e.hit_on_appearance ? 1 : 0, 0)

// The mean of `values`, or `empty` when there are none.
double mean_or(const std::vector<double>& values, double empty);

// "1.02±0.04" (`format` takes the mean and the std), or `none` for no values: the one text form
// of a mean ± std, for the text table and the calibration tables.
std::string mean_pm_std(const MeanStd& m, const char* format = "%.2f\xC2\xB1%.2f",
                        const char* none = "-");

ScenarioMetrics aggregate(const std::string& scenario, const std::string& policy,
                          const std::vector<EpisodeMetrics>& episodes);

}  // namespace sinav
