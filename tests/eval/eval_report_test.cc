// The evaluation's outputs (src/eval/eval_report.cc): the JSON carries every Table II number of
// the evaluation it came from, the per-episode CSV one row per episode with its own counts.
#include "sinav/eval/eval_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "sinav/eval/evaluate.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

EvalResult orca_on_circle(int episodes) {
  const RobotPolicy orca = baseline_robot_policy(BaselinePolicy::kOrca);
  EvalOptions opt;
  opt.episodes = episodes;
  opt.seed = 4;
  EvalResult r = evaluate(eval_env_config(named_scenario("circle_crossing_he"), orca), orca, opt);
  r.summary.scenario = "circle_crossing_he";
  return r;
}

TEST(EvalReport, JsonCarriesTheSummary) {
  const EvalResult r = orca_on_circle(6);
  const nlohmann::json j = nlohmann::json::parse(scenario_metrics_json(r.summary));
  EXPECT_EQ(j["scenario"], "circle_crossing_he");
  EXPECT_EQ(j["episodes"].get<int>(), 6);
  EXPECT_EQ(j["success"].get<int>() + j["collisions"].get<int>() + j["timeouts"].get<int>(), 6);
  EXPECT_EQ(j["proxemic_violations"].get<long long>(), r.summary.proxemic_violations);
  EXPECT_DOUBLE_EQ(j["human_return"]["mean"].get<double>(), r.summary.human_return.mean);
  EXPECT_EQ(j["distance_ratio_human"]["count"].get<int>(), r.summary.distance_ratio_human.count);
  const nlohmann::json a =
      nlohmann::json::parse(scenario_metrics_json_array({r.summary, r.summary}));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1], j);
}

TEST(EvalReport, JsonArrayReadsBackWhatWasWritten) {
  const EvalResult r = orca_on_circle(3);
  ScenarioMetrics m = r.summary;
  m.proxemic_entries = 7;  // distinct values, so a swapped field would show
  m.proxemic_violations = 41;
  const std::vector<ScenarioMetrics> back =
      scenario_metrics_from_json_array(scenario_metrics_json_array({m, r.summary}), "test");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(scenario_metrics_json(back[0]), scenario_metrics_json(m));
  EXPECT_EQ(scenario_metrics_json(back[1]), scenario_metrics_json(r.summary));
  EXPECT_THROW(scenario_metrics_from_json_array("{}", "x.json"), std::invalid_argument);
  EXPECT_THROW(scenario_metrics_from_json_array("[1]", "x.json"), std::invalid_argument);
  EXPECT_THROW(scenario_metrics_from_json_array("not json", "x.json"), std::invalid_argument);
}

TEST(EvalReport, EpisodeCsvHasARowPerEpisodeWithItsCounts) {
  const EvalResult r = orca_on_circle(4);
  const std::string path = ::testing::TempDir() + "/sinav_episodes.csv";
  write_episode_csv(path, r.episodes);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("episode,seed,end,steps,", 0), 0u);
  EXPECT_NE(header.find(",closest_approach"), std::string::npos) << header;
  long long violations = 0, entries = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 19u) << line;  // episode + SINAV_EPISODE_OUTPUTS
    EXPECT_EQ(cells[0], std::to_string(rows));
    EXPECT_EQ(cells[3], std::to_string(r.episodes[rows].steps));
    violations += std::stoll(cells[11]);
    entries += std::stoll(cells[12]);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(violations, r.summary.proxemic_violations);
  EXPECT_EQ(entries, r.summary.proxemic_entries);
  EXPECT_LE(entries, violations);
  EXPECT_THROW(write_episode_csv("/nonexistent_sinav_dir/e.csv", r.episodes), std::runtime_error);
}

TEST(EvalReport, TableHasAHeaderAndARowPerScenario) {
  const EvalResult r = orca_on_circle(2);
  std::ostringstream out;
  print_metrics_table(out, {r.summary, r.summary});
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("scenario", 0), 0u);
  size_t lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 3u);
  EXPECT_NE(text.find("circle_crossing_he"), std::string::npos);
}

}  // namespace
}  // namespace sinav
