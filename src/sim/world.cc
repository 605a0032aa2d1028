#include "sinav/sim/world.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace sinav {
namespace {

class Fnv1a {
 public:
  void add_bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ull;
  }
  template <typename T>
  void add(const T& v) {
    add_bytes(&v, sizeof(T));
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace

const NameTable<Kinematics>& kinematics_names() {
  static const NameTable<Kinematics> names("kinematics", {"unicycle", "holonomic"});
  return names;
}

const NameTable<HumanPolicy>& human_policy_names() {
  static const NameTable<HumanPolicy> names(
      "human policy",
      {"orca", "static", "orca_unaware", "replay", "replay_reactive", "replay_unaware"});
  return names;
}

const NameTable<HumanHumanSpace>& human_human_space_names() {
  static const NameTable<HumanHumanSpace> names("human-human space", {"max", "own", "sum"});
  return names;
}

const NameTable<HumanAtGoal>& human_at_goal_names() {
  static const NameTable<HumanAtGoal> names("human at goal rule", {"stop", "return"});
  return names;
}

void for_each_field(AgentParams& a, FieldVisitor& v, AgentFields fields) {
  const bool all = fields == AgentFields::kAll, human = fields == AgentFields::kSceneHuman;
  const RealRange kPlace{-1e5, 1e5, "±100000 m"};
  v.point({"start", "m", "initial position"}, a.start, kPlace);
  v.point({"goal", "m", "goal position"}, a.goal, kPlace);
  v.real({"radius", "m", "disc radius"}, a.radius, {1e-3, 10.0, "(0, 10] m"});
  v.real({"v_pref", "m/s", "preferred (and maximum) speed"}, a.v_pref,
         {1e-3, 100.0, "(0, 100] m/s"});
  if (all || human) {
    v.real({"c", "", "ORCA cooperation"}, a.cooperation, {0.0, 1.0, "[0, 1]"});
    v.real({"r_prox", "m", "personal space"}, a.r_prox, {0.0, 10.0, "[0, 10] m"});
  }
  if (!human) {
    v.real({"heading", "rad", "initial heading"}, a.start_heading, {-10.0, 10.0, "[-10, 10] rad"});
  }
  if (all || human) {
    // A scene file's humans walk by ORCA or stand; the replays need a recording's track.
    const std::vector<std::string>& names = human_policy_names().names();
    static const std::vector<std::string> scene_policies(names.begin(), names.begin() + 3);
    int index = static_cast<int>(a.policy);
    v.choice({"policy", "", "how the human moves"}, index, all ? names : scene_policies);
    a.policy = static_cast<HumanPolicy>(index);
  }
}

void for_each_field(SimConfig& c, FieldVisitor& v) {
  v.real({"dt", "s", "time step"}, c.dt, {1e-3, 10.0, "[0.001, 10] s"});
  v.real({"time_horizon", "s", "ORCA tau"}, c.time_horizon, {kPositive, kInf, "> 0 s"});
  v.real({"neighbor_dist", "m", "ORCA neighbour radius (centre distance)"}, c.neighbor_dist,
         {kPositive, kInf, "> 0 m"});
  v.real({"safety_margin", "m",
          "added to the radius ORCA plans with; collisions use the true radius"},
         c.safety_margin, {0.0, 0.999, "[0, 1) m"});
  v.real({"goal_tolerance", "m", "an agent is at its goal within this distance"},
         c.goal_tolerance, {kPositive, kInf, "> 0 m"});
  v.real({"robot_cooperation", "", "c of the `orca` robot policy"}, c.robot_cooperation,
         {0.0, 1.0, "[0, 1]"});
  int_field(v, {"grid_threshold", "agents", "use the uniform neighbour grid from this many agents on"},
            c.grid_threshold, {2, int64_t{1} << 30});
  enum_field(v, {"kinematics", "", "robot motion model"}, c.kinematics, kinematics_names());
  v.real({"time_limit_ratio", "",
          "an agent's time limit is `time_limit_ratio · abs(goal − start) / v_pref + "
          "time_limit_extra` (SPEC §4; the robot's ends its episode with a timeout)"},
         c.time_limit_ratio, {0.0, 1000.0, "[0, 1000]"});
  v.real({"time_limit_extra", "s", "see `time_limit_ratio`; not both 0"}, c.time_limit_extra,
         {0.0, 1.0e6, "[0, 1e6] s"});
  v.real({"human_robot_space", "",
          "share of its personal space `r_prox_i` a human keeps from the robot: 1 the whole "
          "space, 0 collision avoidance only (\"humans aim to maintain d_i0 >= 0 when "
          "interacting with the robot\"); docs/calibration.md"},
         c.human_robot_space, {0.0, 1.0, "[0, 1]"});
  v.real({"human_robot_horizon", "s",
          "ORCA time horizon a human uses against the robot (against humans: `time_horizon`)"},
         c.human_robot_horizon, {kPositive, kInf, "> 0 s"});
  enum_field(v,
             {"human_human_space", "",
              "the personal space human i keeps from human j: `max(r_prox_i, r_prox_j)`, its own "
              "`r_prox_i`, or `r_prox_i + r_prox_j` (\"they react according to d_ij >= 0 and thus "
              "respect each proxemic radius\")"},
             c.human_human_space, human_human_space_names());
  enum_field(v,
             {"human_at_goal", "",
              "a human at its goal walks back to its start, then to its goal again, and so on "
              "(its ratios use the first arrival), or stands there (others avoid it)"},
             c.human_at_goal, human_at_goal_names());
}

void SimConfig::validate() const {
  check_fields(*this, "sim");
  if (time_limit_ratio <= 0.0 && time_limit_extra <= 0.0) {
    throw std::invalid_argument("sim.time_limit_extra = 0 must be > 0 s when "
                                "sim.time_limit_ratio is 0 (an agent needs a time limit)");
  }
}

double agent_time_limit(const SimConfig& config, const AgentParams& agent) {
  return std::min(config.time_limit_ratio * norm(agent.goal - agent.start) / agent.v_pref +
                      config.time_limit_extra,
                  kMaxEpisodeSteps * config.dt);
}

World initial_world(const Scene& scene) {
  const int n = scene.num_agents();
  World w;
  w.pos.resize(n);
  w.vel.assign(n, Vec2{});
  w.at_goal.assign(n, 0);
  w.path_length.assign(n, 0.0);
  w.arrival_time.assign(n, -1.0);
  w.legs.assign(n, 0);
  for (int i = 0; i < n; ++i) w.pos[i] = scene.agents[i].start;
  w.robot_heading = n > 0 ? scene.agents[0].start_heading : 0.0;
  return w;
}

uint64_t hash_world(const World& world) {
  Fnv1a h;
  h.add(world.time);
  h.add(world.step);
  h.add(world.robot_heading);
  h.add_bytes(world.pos.data(), world.pos.size() * sizeof(Vec2));
  h.add_bytes(world.vel.data(), world.vel.size() * sizeof(Vec2));
  h.add_bytes(world.at_goal.data(), world.at_goal.size());
  h.add_bytes(world.path_length.data(), world.path_length.size() * sizeof(double));
  h.add_bytes(world.arrival_time.data(), world.arrival_time.size() * sizeof(double));
  h.add_bytes(world.legs.data(), world.legs.size() * sizeof(int32_t));
  return h.value();
}

}  // namespace sinav
