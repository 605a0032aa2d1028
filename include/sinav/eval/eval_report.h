// Printing evaluation results: the text table, the JSON objects (`sinav eval --json`) and the
// per-episode CSV (`--out`).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "sinav/eval/evaluate.h"

namespace sinav {

// One JSON object (as text) with the Table II keys of SPEC §8.
std::string scenario_metrics_json(const ScenarioMetrics& m);
// A JSON array of scenario_metrics_json objects.
std::string scenario_metrics_json_array(const std::vector<ScenarioMetrics>& all);
// Reads such an array back (the aggregated fields; missing keys keep their defaults). Throws
// std::invalid_argument naming `source` when the text is not an array of objects.
std::vector<ScenarioMetrics> scenario_metrics_from_json_array(const std::string& text,
                                                              const std::string& source);
// An aligned text table, one row per scenario.
void print_metrics_table(std::ostream& out, const std::vector<ScenarioMetrics>& all);
// One row per episode: seed, end, steps, ratios, violations, human return, ...
void write_episode_csv(const std::string& path, const std::vector<EpisodeMetrics>& episodes);

}  // namespace sinav
