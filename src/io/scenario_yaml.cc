#include "sinav/io/scenario_yaml.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "field_yaml.h"
#include "sinav/io/eth_ucy.h"
#include "yaml_strict.h"

namespace sinav {
namespace {

// A scene file's `sim:` section, through SimConfig's field table.
void read_sim_config(io::StrictMap& m, SimConfig* cfg) {
  io::YamlFieldReader reader(m);
  for_each_field(*cfg, reader);
  m.finish();
}

}  // namespace

Scene parse_scene_yaml(const std::string& text, const std::string& file) {
  using io::StrictMap;
  const YAML::Node root = io::parse_yaml(text, file);
  if (!root.IsMap()) {
    throw std::invalid_argument(io::located(file, root, "a scene file must be a map with keys robot, humans"));
  }
  StrictMap top(root, file, "");
  Scene scene;
  scene.name = file;
  if (top.has("sim")) {
    StrictMap sim = top.child("sim");
    read_sim_config(sim, &scene.config);
  }
  scene.time_limit =
      top.number("time_limit", 0.0, 0.0, 1e6, "[0, 1e6] s (0: the default; at most 100000 steps)");
  if (top.has("name")) scene.name = top.text("name", file);

  if (!top.has("robot")) top.fail(root, "robot", "is required");
  StrictMap r = top.child("robot");
  AgentParams robot;
  robot.start = r.vec2("start");
  robot.goal = r.vec2("goal");
  robot.radius = r.number("radius", 0.3, 1e-3, 10.0, "(0, 10] m");
  robot.v_pref = r.number("v_pref", 1.0, 1e-3, 100.0, "(0, 100] m/s");
  const Vec2 d = robot.goal - robot.start;
  robot.start_heading = r.number("heading", std::atan2(d.y, d.x), -10.0, 10.0, "[-10, 10] rad");
  r.finish();
  scene.agents.push_back(robot);

  const YAML::Node humans = top.node("humans");
  if (humans.IsDefined() && !humans.IsNull()) {
    if (!humans.IsSequence()) top.fail(humans, "humans", "must be a list of humans");
    if (humans.size() > static_cast<size_t>(kMaxHumans)) {
      top.fail(humans, "humans",
               "has " + std::to_string(humans.size()) + " humans; at most " +
                   std::to_string(kMaxHumans) + " are allowed");
    }
    for (size_t k = 0; k < humans.size(); ++k) {
      StrictMap h(humans[k], file, "humans[" + std::to_string(k) + "]");
      AgentParams a;
      a.start = h.vec2("start");
      a.goal = h.vec2("goal");
      a.radius = h.number("radius", 0.3, 1e-3, 10.0, "(0, 10] m");
      a.v_pref = h.number("v_pref", 1.0, 1e-3, 100.0, "(0, 100] m/s");
      a.r_prox = h.number("r_prox", 0.0, 0.0, 10.0, "[0, 10] m");
      a.cooperation = h.number("c", 0.5, 0.0, 1.0, "[0, 1]");
      // replay and replay_reactive need a recorded track: only the recorded scenes have them.
      const std::vector<std::string> scene_policies(human_policy_names().begin(),
                                                    human_policy_names().begin() + 3);
      const std::string policy = h.text("policy", "orca", scene_policies);
      a.policy = static_cast<HumanPolicy>(std::find(human_policy_names().begin(),
                                                    human_policy_names().end(), policy) -
                                          human_policy_names().begin());
      const Vec2 dh = a.goal - a.start;
      a.start_heading = std::atan2(dh.y, dh.x);
      h.finish();
      // Agents that start overlapping collide before the first step (three humans on one point
      // used to move in lockstep, colliding every step).
      for (size_t other = 0; other < scene.agents.size(); ++other) {
        const AgentParams& b = scene.agents[other];
        if (norm(a.start - b.start) < a.radius + b.radius) {
          h.fail(humans[k], "start",
                 "overlaps the start of " +
                     (other == 0 ? std::string("the robot")
                                 : "humans[" + std::to_string(other - 1) + "]") +
                     " (centres closer than the sum of the radii): every agent needs a free "
                     "start");
        }
      }
      scene.agents.push_back(a);
    }
  }
  top.finish();
  return scene;
}

Scene load_scene_yaml(const std::string& path) {
  return parse_scene_yaml(io::read_text_file(path), path);
}

bool is_scene_path(const std::string& name) {
  auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with(".yaml") || ends_with(".yml");
}

bool is_scene_file(const std::string& path) {
  try {
    // The same reader as every other file (size limit, directories, repeated keys); a file it
    // rejects is not taken for a scene here and gets its error from the config reader.
    const YAML::Node root = io::parse_yaml(io::read_text_file(path), path);
    if (!root.IsMap()) return false;
    return (root["robot"] || root["humans"]) && !root["scenario"];
  } catch (const std::exception&) {
    return false;
  }
}

bool is_mixture_name(const std::string& name) {
  return !is_scene_path(name) && name.find('+') != std::string::npos;
}

ScenarioSpec mixture_scenario(const std::string& name) {
  ScenarioMixture mix;
  int generated = 0;
  size_t begin = 0;
  while (begin <= name.size()) {
    const size_t end = std::min(name.find('+', begin), name.size());
    std::string part = name.substr(begin, end - begin);
    begin = end + 1;
    const std::string where = "mixture '" + name + "', part '" + part + "': ";
    double weight = 1.0;
    if (const size_t star = part.find('*'); star != std::string::npos) {
      const std::string w = part.substr(star + 1);
      char* stop = nullptr;
      weight = std::strtod(w.c_str(), &stop);
      if (w.empty() || *stop != '\0' || !std::isfinite(weight) || weight <= 0.0) {
        throw std::invalid_argument(where + "the weight after '*' must be a number > 0");
      }
      part.resize(star);
    }
    if (is_scene_path(part)) {
      throw std::invalid_argument(where + "a scene file cannot be part of a mixture");
    }
    ScenarioSpec spec;
    try {
      spec = resolve_scenario(part);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + e.what());  // a recording's contents: the file's fault
    }
    if (std::holds_alternative<CircleCrossing>(spec.kind) ||
        std::holds_alternative<SquareCrossing>(spec.kind)) {
      if (++generated > 1) {
        throw std::invalid_argument(where +
                                    "a mixture holds at most one circle or square "
                                    "crossing (their keys are the mixture's)");
      }
    }
    mix.parts.push_back(std::move(spec));
    mix.weights.push_back(weight);
  }
  // Each weight is finite; their sum must be too, or the draw (u * sum) picks the last part.
  double total = 0.0;
  for (double w : mix.weights) total += w;
  if (!std::isfinite(total)) {
    throw std::invalid_argument("mixture '" + name +
                                "': the weights add up to more than the largest number (about "
                                "1.8e308); give them smaller, in the same ratio");
  }
  ScenarioSpec spec;
  spec.name = name;
  spec.kind = std::move(mix);
  return spec;
}

ScenarioSpec resolve_scenario(const std::string& name, int num_humans) {
  if (is_mixture_name(name)) {
    ScenarioSpec spec = mixture_scenario(name);
    if (num_humans >= 0 && !set_scenario_generated_humans(spec, num_humans)) {
      throw std::invalid_argument("mixture " + name +
                                  " has no circle or square crossing; --humans cannot apply");
    }
    return spec;
  }
  if (is_recorded_scene_name(name)) {
    if (num_humans >= 0) {
      throw std::invalid_argument("recorded scene " + name +
                                  ": the recording decides its people; --humans cannot change that");
    }
    return recorded_scenario(name);
  }
  if (!is_scene_path(name)) {
    const std::vector<std::string> built_in = scenario_names();
    if (std::find(built_in.begin(), built_in.end(), name) == built_in.end()) {
      std::string valid;
      for (const std::string& n : all_scenario_names()) valid += (valid.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown scenario '" + name + "' (valid: " + valid +
                                  ", a mixture of them joined by '+', or a path ending in .yaml)");
    }
    return scenario_by_name(name, num_humans);
  }
  const Scene scene = load_scene_yaml(name);
  if (num_humans >= 0 && num_humans != scene.num_humans()) {
    throw std::invalid_argument("scenario file " + name + " has " +
                                std::to_string(scene.num_humans()) +
                                " humans; --humans cannot change that");
  }
  ScenarioSpec spec;
  spec.name = name;
  spec.sim = scene.config;
  spec.kind = FileScenario{name, scene.agents, scene.time_limit};
  return spec;
}

}  // namespace sinav
