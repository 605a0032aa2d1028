#include "sinav/io/scenario_yaml.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim_config_yaml.h"
#include "yaml_strict.h"

namespace sinav {
namespace io {

void read_sim_config(StrictMap& m, SimConfig* cfg) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  cfg->dt = m.number("dt", cfg->dt, 1e-6, 10.0, "(0, 10] s");
  cfg->time_horizon = m.number("time_horizon", cfg->time_horizon, 1e-6, kInf, "> 0 s");
  cfg->neighbor_dist = m.number("neighbor_dist", cfg->neighbor_dist, 1e-6, kInf, "> 0 m");
  cfg->safety_margin = m.number("safety_margin", cfg->safety_margin, 0.0, 0.999, "[0, 1) m");
  cfg->goal_tolerance = m.number("goal_tolerance", cfg->goal_tolerance, 1e-6, kInf, "> 0 m");
  cfg->robot_cooperation =
      m.number("robot_cooperation", cfg->robot_cooperation, 0.0, 1.0, "[0, 1]");
  cfg->grid_threshold = m.integer("grid_threshold", cfg->grid_threshold, 2, 1 << 30);
  const std::string kin = m.text("kinematics",
                                 cfg->kinematics == Kinematics::kUnicycle ? "unicycle" : "holonomic",
                                 {"unicycle", "holonomic"});
  cfg->kinematics = kin == "unicycle" ? Kinematics::kUnicycle : Kinematics::kHolonomic;
  cfg->time_limit_ratio =
      m.number("time_limit_ratio", cfg->time_limit_ratio, 0.0, 1000.0, "[0, 1000]");
  cfg->time_limit_extra =
      m.number("time_limit_extra", cfg->time_limit_extra, 0.0, 1.0e6, "[0, 1e6] s");
  cfg->human_robot_space =
      m.number("human_robot_space", cfg->human_robot_space, 0.0, 1.0, "[0, 1]");
  cfg->human_robot_horizon =
      m.number("human_robot_horizon", cfg->human_robot_horizon, 1e-6, kInf, "> 0 s");
  const std::string hh = m.text("human_human_space", human_human_space_name(cfg->human_human_space),
                                {"max", "own", "sum"});
  cfg->human_human_space = hh == "max"   ? HumanHumanSpace::kMax
                           : hh == "own" ? HumanHumanSpace::kOwn
                                         : HumanHumanSpace::kSum;
  const std::string at_goal =
      m.text("human_at_goal", human_at_goal_name(cfg->human_at_goal), {"stop", "return"});
  cfg->human_at_goal = at_goal == "stop" ? HumanAtGoal::kStop : HumanAtGoal::kReturn;
  m.finish();
}

}  // namespace io

Scene parse_scene_yaml(const std::string& text, const std::string& file) {
  using io::StrictMap;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const YAML::Node root = io::parse_yaml(text, file);
  if (!root.IsMap()) {
    throw std::invalid_argument(io::located(file, root, "a scene file must be a map with keys robot, humans"));
  }
  StrictMap top(root, file, "");
  Scene scene;
  scene.name = file;
  if (top.has("sim")) {
    StrictMap sim = top.child("sim");
    io::read_sim_config(sim, &scene.config);
  }
  scene.time_limit = top.number("time_limit", 0.0, 0.0, kInf, ">= 0 s (0: the default)");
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
    for (size_t k = 0; k < humans.size(); ++k) {
      StrictMap h(humans[k], file, "humans[" + std::to_string(k) + "]");
      AgentParams a;
      a.start = h.vec2("start");
      a.goal = h.vec2("goal");
      a.radius = h.number("radius", 0.3, 1e-3, 10.0, "(0, 10] m");
      a.v_pref = h.number("v_pref", 1.0, 1e-3, 100.0, "(0, 100] m/s");
      a.r_prox = h.number("r_prox", 0.0, 0.0, 10.0, "[0, 10] m");
      a.cooperation = h.number("c", 0.5, 0.0, 1.0, "[0, 1]");
      const std::string policy = h.text("policy", "orca", {"orca", "static"});
      a.policy = policy == "orca" ? HumanPolicy::kOrca : HumanPolicy::kStatic;
      const Vec2 dh = a.goal - a.start;
      a.start_heading = std::atan2(dh.y, dh.x);
      h.finish();
      scene.agents.push_back(a);
    }
  }
  top.finish();
  return scene;
}

Scene load_scene_yaml(const std::string& path) {
  return parse_scene_yaml(io::read_text_file(path), path);
}

}  // namespace sinav
