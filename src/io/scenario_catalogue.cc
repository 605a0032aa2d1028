#include "sinav/io/scenario_catalogue.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "sinav/base/name_table.h"
#include "sinav/io/eth_ucy.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav {
namespace {

using Key = ScenarioNameError::Key;

struct BuiltIn {
  const char* name;
  ScenarioKind kind;
};

CircleCrossing circle(ProxemicMode proxemics) {
  CircleCrossing c;
  c.proxemics = proxemics;
  return c;
}

Passing passing(double r_prox, bool standing, bool random_layout = false) {
  Passing p;
  p.r_prox = r_prox;
  p.standing = standing;
  p.random_layout = random_layout;
  return p;
}

const std::vector<BuiltIn>& built_ins() {
  static const std::vector<BuiltIn> table = {
      {"circle_crossing", circle(ProxemicMode::kMixed)},
      {"circle_crossing_ho", circle(ProxemicMode::kHomogeneous)},
      {"circle_crossing_he", circle(ProxemicMode::kHeterogeneous)},
      {"passing_prox", passing(0.8, false)},
      {"passing_noprox", passing(0.0, false)},
      {"standing_prox", passing(0.8, true)},
      {"standing_noprox", passing(0.0, true)},
      {"pedestrian_zone", passing(0.8, false, true)},
      {"square_crossing", SquareCrossing{}},
  };
  return table;
}

// The recorded scenes and their files in data/eth_ucy/ (its README).
struct RecordedEntry {
  const char* scene;
  std::vector<std::string> files;
};

const std::vector<RecordedEntry>& recorded_entries() {
  static const std::vector<RecordedEntry> table = {
      {"eth", {"biwi_eth"}},
      {"hotel", {"biwi_hotel"}},
      {"univ", {"students001", "students003"}},
      {"zara1", {"crowds_zara01"}},
      {"zara2", {"crowds_zara02"}},
  };
  return table;
}

constexpr const char* kReactive = "_reactive";

// The recorded scene of a name ("eth_reactive": eth's files, reactive people); nullptr if none.
const RecordedEntry* recorded_entry(const std::string& name, bool* reactive) {
  for (const RecordedEntry& e : recorded_entries()) {
    if (name == e.scene || name == e.scene + std::string(kReactive)) {
      *reactive = name != e.scene;
      return &e;
    }
  }
  return nullptr;
}

ScenarioSpec recorded_scenario(const std::string& name, const RecordedEntry& entry, bool reactive) {
  RecordedScene rs;
  rs.files = entry.files;
  rs.people = reactive ? HumanPolicy::kReplayReactive : HumanPolicy::kReplay;
  load_recordings(&rs);
  ScenarioSpec spec;
  spec.name = name;
  spec.kind = std::move(rs);
  return spec;
}

[[noreturn]] void unknown_scenario(const std::string& name) {
  throw ScenarioNameError(
      Key::kName, unknown_name_message("scenario", name, scenario_names(),
                                       ", a mixture of them joined by '+' (docs/scenarios.md), "
                                       "or a scene file path ending in .yaml"));
}

// One part of a mixture's name, "NAME" or "NAME*W", as its spec and weight.
std::pair<ScenarioSpec, double> mixture_part(const std::string& mixture, std::string part) {
  const std::string where = "mixture '" + mixture + "', part '" + part + "': ";
  double weight = 1.0;
  if (const size_t star = part.find('*'); star != std::string::npos) {
    const std::string w = part.substr(star + 1);
    char* stop = nullptr;
    weight = std::strtod(w.c_str(), &stop);
    if (w.empty() || *stop != '\0' || !std::isfinite(weight) || weight <= 0.0) {
      throw ScenarioNameError(Key::kName, where + "the weight after '*' must be a number > 0");
    }
    part.resize(star);
  }
  if (is_scene_path(part)) {
    throw ScenarioNameError(Key::kName, where + "a scene file cannot be part of a mixture");
  }
  try {
    return {named_scenario(part), weight};
  } catch (const ScenarioNameError& e) {
    throw ScenarioNameError(Key::kName, where + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + e.what());  // a recording's contents: the file's fault
  }
}

ScenarioSpec mixture_scenario(const std::string& name) {
  ScenarioMixture mix;
  int generated = 0;
  for (size_t begin = 0; begin <= name.size();) {
    const size_t end = std::min(name.find('+', begin), name.size());
    auto [spec, weight] = mixture_part(name, name.substr(begin, end - begin));
    if (std::holds_alternative<CircleCrossing>(spec.kind) ||
        std::holds_alternative<SquareCrossing>(spec.kind)) {
      if (++generated > 1) {
        throw ScenarioNameError(Key::kName, "mixture '" + name + "', part '" +
                                                name.substr(begin, end - begin) +
                                                "': a mixture holds at most one circle or square "
                                                "crossing (their keys are the mixture's)");
      }
    }
    mix.parts.push_back(std::move(spec));
    mix.weights.push_back(weight);
    begin = end + 1;
  }
  // Each weight is finite; their sum must be too, or the draw (u * sum) picks the last part.
  double total = 0.0;
  for (double w : mix.weights) total += w;
  if (!std::isfinite(total)) {
    throw ScenarioNameError(Key::kName,
                            "mixture '" + name +
                                "': the weights add up to more than the largest number (about "
                                "1.8e308); give them smaller, in the same ratio");
  }
  ScenarioSpec spec;
  spec.name = name;
  spec.kind = std::move(mix);
  return spec;
}

ScenarioSpec scene_file_scenario(const std::string& path) {
  Scene scene;
  try {
    scene = load_scene_yaml(path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());  // the file's contents, not the name
  }
  ScenarioSpec spec;
  spec.name = path;
  spec.sim = scene.config;
  spec.kind = FileScenario{path, scene.agents, scene.time_limit};
  return spec;
}

// The number of humans asked for, where the scenario's kind lets it be set.
void set_humans(ScenarioSpec& spec, int humans) {
  const std::string& name = spec.name;
  const std::string n = std::to_string(humans);
  if (std::holds_alternative<RecordedScene>(spec.kind)) {
    throw ScenarioNameError(Key::kHumans, "does not apply to a recorded scene ('" + name +
                                              "'): the recording decides its people");
  }
  if (std::holds_alternative<Passing>(spec.kind)) {
    if (humans == 2) return;
    throw ScenarioNameError(Key::kHumans,
                            n + " is not allowed (allowed: 2; " + name + " has exactly 2 humans)");
  }
  if (std::holds_alternative<FileScenario>(spec.kind)) {
    if (humans == scenario_num_humans(spec)) return;
    throw ScenarioNameError(Key::kHumans, n + " does not match the scene file, which has " +
                                              std::to_string(scenario_num_humans(spec)) +
                                              " humans");
  }
  if (!set_scenario_generated_humans(spec, humans)) {
    throw ScenarioNameError(Key::kHumans, "does not apply: the mixture '" + name +
                                              "' has no circle or square crossing");
  }
}

}  // namespace

const std::vector<std::string>& built_in_scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const BuiltIn& b : built_ins()) out.push_back(b.name);
    return out;
  }();
  return names;
}

const std::vector<std::string>& recorded_scene_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const RecordedEntry& e : recorded_entries()) out.push_back(e.scene);
    for (const RecordedEntry& e : recorded_entries())
      out.push_back(e.scene + std::string(kReactive));
    return out;
  }();
  return names;
}

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = built_in_scenario_names();
    out.insert(out.end(), recorded_scene_names().begin(), recorded_scene_names().end());
    return out;
  }();
  return names;
}

void check_scenario_name(const std::string& name) {
  for (const std::string& n : scenario_names()) {
    if (n == name) return;
  }
  unknown_scenario(name);
}

ScenarioSpec named_scenario(const std::string& name) {
  for (const BuiltIn& b : built_ins()) {
    if (name == b.name) return {name, b.kind, {}, {}, {}};
  }
  bool reactive = false;
  if (const RecordedEntry* e = recorded_entry(name, &reactive)) {
    return recorded_scenario(name, *e, reactive);
  }
  unknown_scenario(name);
}

bool is_mixture_name(const std::string& name) {
  return !is_scene_path(name) && name.find('+') != std::string::npos;
}

ScenarioSpec resolve_scenario(const std::string& name, int humans) {
  ScenarioSpec spec = is_scene_path(name)     ? scene_file_scenario(name)
                      : is_mixture_name(name) ? mixture_scenario(name)
                                              : named_scenario(name);
  if (humans >= 0) set_humans(spec, humans);
  return spec;
}

}  // namespace sinav
