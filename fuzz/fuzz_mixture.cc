// libFuzzer target: scenario names, mixtures above all (`circle_crossing*3+hotel+univ`,
// io/scenario_yaml.h), as --scenario and as scenario.name. A name resolves or throws
// std::invalid_argument (what was typed: exit 2); a mixture that resolves has positive weights
// with a finite sum, parts that are not mixtures, and draws episodes from one seed alike.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>

#include "sinav/env/scenario.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/io/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 400) return 0;  // a name, not a file
  const std::string name(reinterpret_cast<const char*>(data), size);
  if (sinav::is_scene_path(name)) return 0;  // scene files: fuzz_scene
  sinav::ScenarioSpec spec;
  try {
    spec = sinav::resolve_scenario(name);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  if (const auto* m = std::get_if<sinav::ScenarioMixture>(&spec.kind)) {
    if (m->parts.empty() || m->parts.size() != m->weights.size()) __builtin_trap();
    double total = 0.0;
    for (size_t i = 0; i < m->parts.size(); ++i) {
      if (!(m->weights[i] > 0.0) || !std::isfinite(m->weights[i])) __builtin_trap();
      if (std::holds_alternative<sinav::ScenarioMixture>(m->parts[i].kind)) __builtin_trap();
      total += m->weights[i];
    }
    if (!std::isfinite(total)) __builtin_trap();
  }
  std::string part;
  sinav::scenario_people(spec, &part);
  for (uint64_t seed = 0; seed < 3; ++seed) {
    const sinav::Scene a = sinav::make_scene(spec, seed), b = sinav::make_scene(spec, seed);
    if (a.agents.size() != b.agents.size() || a.agents.empty()) __builtin_trap();
    for (size_t i = 0; i < a.agents.size(); ++i) {
      if (!(a.agents[i].start == b.agents[i].start)) __builtin_trap();
    }
  }
  // The same name as a config's scenario.name reads, or is refused as typed.
  try {
    sinav::parse_experiment_config("", "--set", {sinav::scenario_name_override(name)});
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
