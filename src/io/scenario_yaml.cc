#include "sinav/io/scenario_yaml.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "field_yaml.h"
#include "yaml_strict.h"

namespace sinav {
namespace {

// A scene file's `sim:` section, through SimConfig's field table.
void read_sim_config(io::StrictMap& m, SimConfig* cfg) {
  io::YamlFieldReader reader(m);
  for_each_field(*cfg, reader);
  m.finish();
}

// The robot or a human, through AgentParams' field table. A human heads for its goal; so does the
// robot unless its `heading` is given.
AgentParams read_agent(io::StrictMap& m, AgentFields fields) {
  AgentParams a;
  a.start_heading = std::numeric_limits<double>::quiet_NaN();
  io::YamlFieldReader reader(m);
  for_each_field(a, reader, fields);
  m.finish();
  if (std::isnan(a.start_heading)) {
    const Vec2 d = a.goal - a.start;
    a.start_heading = std::atan2(d.y, d.x);
  }
  return a;
}

// Agents that start overlapping collide before the first step (three humans on one point used to
// move in lockstep, colliding every step).
void check_free_start(const io::StrictMap& h, const YAML::Node& at, const AgentParams& a,
                      const std::vector<AgentParams>& placed) {
  for (size_t other = 0; other < placed.size(); ++other) {
    const AgentParams& b = placed[other];
    if (norm(a.start - b.start) < a.radius + b.radius) {
      h.fail(at, "start",
             "overlaps the start of " +
                 (other == 0 ? std::string("the robot")
                             : "humans[" + std::to_string(other - 1) + "]") +
                 " (centres closer than the sum of the radii): every agent needs a free start");
    }
  }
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
  scene.agents.push_back(read_agent(r, AgentFields::kSceneRobot));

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
      const AgentParams a = read_agent(h, AgentFields::kSceneHuman);
      check_free_start(h, humans[k], a, scene.agents);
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

}  // namespace sinav
