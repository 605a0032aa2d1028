#include "sinav/eval/eval_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sinav/base/files.h"

namespace sinav {
namespace {

nlohmann::json to_json(const MeanStd& m) {
  return {{"mean", m.mean}, {"std", m.std}, {"count", m.count}};
}
template <typename T>
nlohmann::json to_json(const T& v) {
  return v;
}

void from_json_value(const nlohmann::json& j, MeanStd* m) {
  if (!j.is_object()) return;
  m->mean = j.value("mean", 0.0);
  m->std = j.value("std", 0.0);
  m->count = j.value("count", 0);
}
template <typename T>
void from_json_value(const nlohmann::json& j, T* v) {
  *v = j.get<T>();
}

nlohmann::json to_json(const ScenarioMetrics& m) {
  nlohmann::json j;
#define SINAV_MEMBER(type, name) j[#name] = to_json(m.name);
  SINAV_SCENARIO_METRICS_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return j;
}

// Members missing from the object keep their defaults (files written before they existed).
ScenarioMetrics from_json(const nlohmann::json& j) {
  ScenarioMetrics m;
#define SINAV_MEMBER(type, name) \
  if (j.contains(#name) && !j[#name].is_null()) from_json_value(j[#name], &m.name);
  SINAV_SCENARIO_METRICS_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return m;
}

// A CSV cell: integers and names as they are, reals with `decimals` digits.
std::string csv_cell(const char* v, int) { return v; }
std::string csv_cell(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
template <typename Int>
std::string csv_cell(Int v, int) {
  return std::to_string(v);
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
  std::snprintf(line, sizeof(line), "%-20s %-18s %5s %5s %5s %6s %6s %6s  %-11s %-11s %-11s %-11s %-12s %-11s %s\n",
                "scenario", "policy", "eps", "succ", "col", "tmout", "#viol", "#entr", "dist robot",
                "dist human", "time robot", "time human", "human return", "closest (m)",
                "h-h col/viol");
  out << line;
  for (const ScenarioMetrics& m : all) {
    std::string policy = m.policy;
    if (policy.size() > 18) policy = "…" + policy.substr(policy.size() - 17);
    std::snprintf(line, sizeof(line),
                  "%-20s %-18s %5d %5d %5d %6d %6lld %6lld  %-11s %-11s %-11s %-11s %-12s %-11s %lld/%lld\n",
                  m.scenario.c_str(), policy.c_str(), m.episodes, m.success, m.collisions,
                  m.timeouts, m.proxemic_violations, m.proxemic_entries,
                  mean_pm_std(m.distance_ratio_robot).c_str(),
                  mean_pm_std(m.distance_ratio_human).c_str(), mean_pm_std(m.time_ratio_robot).c_str(),
                  mean_pm_std(m.time_ratio_human).c_str(), mean_pm_std(m.human_return).c_str(),
                  mean_pm_std(m.closest_approach).c_str(), m.human_human_collisions, m.human_human_violations);
    out << line;
  }
}

void write_episode_csv(const std::string& path, const std::vector<EpisodeMetrics>& episodes) {
  std::ostringstream out;
  out << "episode";
#define SINAV_HEADER(name, value, decimals) out << "," #name;
  SINAV_EPISODE_OUTPUTS(SINAV_HEADER)
#undef SINAV_HEADER
  out << "\n";
  for (size_t k = 0; k < episodes.size(); ++k) {
    const EpisodeMetrics& e = episodes[k];
    out << k;
#define SINAV_CELL(name, value, decimals) out << "," << csv_cell(value, decimals);
    SINAV_EPISODE_OUTPUTS(SINAV_CELL)
#undef SINAV_CELL
    out << "\n";
  }
  write_file_atomic(path, out.str());
}

}  // namespace sinav
