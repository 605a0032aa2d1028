#include "sinav/eval_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sinav/base/files.h"

namespace sinav {
namespace {

nlohmann::json to_json(const MeanStd& m) { return {{"mean", m.mean}, {"std", m.std}, {"count", m.count}}; }

nlohmann::json to_json(const ScenarioMetrics& m) {
  return {{"scenario", m.scenario},
          {"policy", m.policy},
          {"episodes", m.episodes},
          {"success", m.success},
          {"collisions", m.collisions},
          {"timeouts", m.timeouts},
          {"proxemic_violations", m.proxemic_violations},
          {"proxemic_entries", m.proxemic_entries},
          {"distance_ratio_robot", to_json(m.distance_ratio_robot)},
          {"distance_ratio_human", to_json(m.distance_ratio_human)},
          {"time_ratio_robot", to_json(m.time_ratio_robot)},
          {"time_ratio_human", to_json(m.time_ratio_human)},
          {"human_return", to_json(m.human_return)},
          {"closest_approach", to_json(m.closest_approach)},
          {"human_human_collisions", m.human_human_collisions},
          {"human_human_violations", m.human_human_violations}};
}

MeanStd mean_std_from(const nlohmann::json& j) {
  MeanStd m;
  if (!j.is_object()) return m;
  m.mean = j.value("mean", 0.0);
  m.std = j.value("std", 0.0);
  m.count = j.value("count", 0);
  return m;
}

ScenarioMetrics from_json(const nlohmann::json& j) {
  ScenarioMetrics m;
  m.scenario = j.value("scenario", "");
  m.policy = j.value("policy", "");
  m.episodes = j.value("episodes", 0);
  m.success = j.value("success", 0);
  m.collisions = j.value("collisions", 0);
  m.timeouts = j.value("timeouts", 0);
  m.proxemic_violations = j.value("proxemic_violations", 0LL);
  m.proxemic_entries = j.value("proxemic_entries", 0LL);
  m.distance_ratio_robot = mean_std_from(j.value("distance_ratio_robot", nlohmann::json()));
  m.distance_ratio_human = mean_std_from(j.value("distance_ratio_human", nlohmann::json()));
  m.time_ratio_robot = mean_std_from(j.value("time_ratio_robot", nlohmann::json()));
  m.time_ratio_human = mean_std_from(j.value("time_ratio_human", nlohmann::json()));
  m.human_return = mean_std_from(j.value("human_return", nlohmann::json()));
  m.closest_approach = mean_std_from(j.value("closest_approach", nlohmann::json()));
  m.human_human_collisions = j.value("human_human_collisions", 0LL);
  m.human_human_violations = j.value("human_human_violations", 0LL);
  return m;
}

std::string pm(const MeanStd& m) {
  if (m.count == 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f±%.2f", m.mean, m.std);
  return buf;
}

}  // namespace

std::string scenario_metrics_json(const ScenarioMetrics& m) { return to_json(m).dump(2); }

std::vector<ScenarioMetrics> scenario_metrics_from_json_array(const std::string& text,
                                                              const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_array()) throw std::invalid_argument(source + ": not a JSON array of metrics");
  std::vector<ScenarioMetrics> out;
  for (const nlohmann::json& item : j) {
    if (!item.is_object()) throw std::invalid_argument(source + ": an item is not an object");
    try {
      out.push_back(from_json(item));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(source + ": " + e.what());
    }
  }
  return out;
}

std::string scenario_metrics_json_array(const std::vector<ScenarioMetrics>& all) {
  nlohmann::json a = nlohmann::json::array();
  for (const ScenarioMetrics& m : all) a.push_back(to_json(m));
  return a.dump(2);
}

void print_metrics_table(std::ostream& out, const std::vector<ScenarioMetrics>& all) {
  char line[512];
  std::snprintf(line, sizeof(line), "%-20s %-18s %5s %5s %5s %6s %6s %6s  %-11s %-11s %-11s %-11s %-12s %s\n",
                "scenario", "policy", "eps", "succ", "col", "tmout", "#viol", "#entr", "dist robot",
                "dist human", "time robot", "time human", "human return", "h-h col/viol");
  out << line;
  for (const ScenarioMetrics& m : all) {
    std::string policy = m.policy;
    if (policy.size() > 18) policy = "…" + policy.substr(policy.size() - 17);
    std::snprintf(line, sizeof(line),
                  "%-20s %-18s %5d %5d %5d %6d %6lld %6lld  %-11s %-11s %-11s %-11s %-12s %lld/%lld\n",
                  m.scenario.c_str(), policy.c_str(), m.episodes, m.success, m.collisions,
                  m.timeouts, m.proxemic_violations, m.proxemic_entries,
                  pm(m.distance_ratio_robot).c_str(),
                  pm(m.distance_ratio_human).c_str(), pm(m.time_ratio_robot).c_str(),
                  pm(m.time_ratio_human).c_str(), pm(m.human_return).c_str(),
                  m.human_human_collisions, m.human_human_violations);
    out << line;
  }
}

void write_episode_csv(const std::string& path, const std::vector<EpisodeMetrics>& episodes) {
  std::ostringstream out;
  out << "episode,seed,end,steps,robot_time,distance_ratio_robot,time_ratio_robot,humans,"
         "humans_arrived,distance_ratio_human_mean,time_ratio_human_mean,proxemic_violations,"
         "proxemic_entries,human_return,human_human_collisions,human_human_violations\n";
  for (size_t e = 0; e < episodes.size(); ++e) {
    const EpisodeMetrics& m = episodes[e];
    const MeanStd dh = mean_std(m.human_distance_ratios), th = mean_std(m.human_time_ratios);
    char line[512];
    std::snprintf(line, sizeof(line), "%zu,%llu,%s,%d,%.3f,%.6f,%.6f,%d,%d,%.6f,%.6f,%d,%d,%.6f,%d,%d\n",
                  e, static_cast<unsigned long long>(m.seed), episode_end_name(m.end), m.steps,
                  m.robot_time, m.robot_distance_ratio, m.robot_time_ratio, m.humans,
                  m.humans_arrived, dh.count ? dh.mean : -1.0, th.count ? th.mean : -1.0,
                  m.proxemic_violations, m.proxemic_entries, m.human_return, m.human_human_collisions,
                  m.human_human_violations);
    out << line;
  }
  write_file_atomic(path, out.str());
}

}  // namespace sinav
