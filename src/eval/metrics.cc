#include "sinav/eval/metrics.h"

#include <cmath>
#include <cstdio>

namespace sinav {

double distance_ratio(double path_length, Vec2 start, Vec2 goal) {
  const double straight = norm(goal - start);
  return straight > 0.0 ? path_length / straight : 1.0;
}

double time_ratio(double time_to_goal, Vec2 start, Vec2 goal, double v_pref) {
  const double ideal = norm(goal - start) / v_pref;
  return ideal > 0.0 ? time_to_goal / ideal : 1.0;
}

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd m;
  m.count = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / values.size();
  double sq = 0.0;
  for (double v : values) sq += (v - m.mean) * (v - m.mean);
  m.std = values.size() > 1 ? std::sqrt(sq / values.size()) : 0.0;
  return m;
}

double mean_or(const std::vector<double>& values, double empty) {
  return values.empty() ? empty : mean_std(values).mean;
}

std::string mean_pm_std(const MeanStd& m, const char* format, const char* none) {
  if (m.count == 0) return none;
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, m.mean, m.std);
  return buf;
}

ScenarioMetrics aggregate(const std::string& scenario, const std::string& policy,
                          const std::vector<EpisodeMetrics>& episodes) {
  ScenarioMetrics s;
  s.scenario = scenario;
  s.policy = policy;
  s.episodes = static_cast<int>(episodes.size());
  std::vector<double> dr_robot, tr_robot, dr_human, tr_human, ret, closest;
  for (const EpisodeMetrics& e : episodes) {
    s.success += e.end == EpisodeEnd::kSuccess;
    s.collisions += e.end == EpisodeEnd::kCollision;
    s.timeouts += e.end == EpisodeEnd::kTimeout;
    s.collisions_with_newcomers += e.end == EpisodeEnd::kCollision && e.hit_by_newcomer;
    s.collisions_on_appearance += e.end == EpisodeEnd::kCollision && e.hit_on_appearance;
    s.proxemic_violations += e.proxemic_violations;
    s.proxemic_entries += e.proxemic_entries;
    s.human_human_collisions += e.human_human_collisions;
    s.human_human_violations += e.human_human_violations;
    if (e.end == EpisodeEnd::kSuccess) {
      dr_robot.push_back(e.robot_distance_ratio);
      tr_robot.push_back(e.robot_time_ratio);
    }
    dr_human.insert(dr_human.end(), e.human_distance_ratios.begin(), e.human_distance_ratios.end());
    tr_human.insert(tr_human.end(), e.human_time_ratios.begin(), e.human_time_ratios.end());
    ret.push_back(e.human_return);
    if (e.closest_approach != kNoHumans) closest.push_back(e.closest_approach);
  }
  s.distance_ratio_robot = mean_std(dr_robot);
  s.time_ratio_robot = mean_std(tr_robot);
  s.distance_ratio_human = mean_std(dr_human);
  s.time_ratio_human = mean_std(tr_human);
  s.human_return = mean_std(ret);
  s.closest_approach = mean_std(closest);
  return s;
}

}  // namespace sinav
