#include "sinav/world.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace sinav {
namespace {

void require(bool ok, const char* field, const char* allowed, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "sim." << field << " = " << value << " is out of range (allowed: " << allowed << ")";
  throw std::invalid_argument(msg.str());
}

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

void SimConfig::validate() const {
  require(dt > 0.0 && dt <= 10.0, "dt", "(0, 10] s", dt);
  require(time_horizon > 0.0, "time_horizon", "> 0 s", time_horizon);
  require(neighbor_dist > 0.0, "neighbor_dist", "> 0 m", neighbor_dist);
  require(safety_margin >= 0.0 && safety_margin < 1.0, "safety_margin", "[0, 1) m", safety_margin);
  require(goal_tolerance > 0.0, "goal_tolerance", "> 0 m", goal_tolerance);
  require(robot_cooperation >= 0.0 && robot_cooperation <= 1.0, "robot_cooperation", "[0, 1]",
          robot_cooperation);
  require(grid_threshold >= 2, "grid_threshold", ">= 2", grid_threshold);
  require(human_robot_space >= 0.0 && human_robot_space <= 1.0, "human_robot_space", "[0, 1]",
          human_robot_space);
  require(time_limit_ratio >= 0.0 && time_limit_ratio <= 1000.0, "time_limit_ratio", "[0, 1000]",
          time_limit_ratio);
  require(time_limit_extra >= 0.0 && time_limit_extra <= 1.0e6, "time_limit_extra", "[0, 1e6] s",
          time_limit_extra);
  require(time_limit_ratio > 0.0 || time_limit_extra > 0.0, "time_limit_extra",
          "> 0 s when time_limit_ratio is 0", time_limit_extra);
  require(human_robot_horizon > 0.0, "human_robot_horizon", "> 0 s", human_robot_horizon);
}

const char* human_human_space_name(HumanHumanSpace rule) {
  switch (rule) {
    case HumanHumanSpace::kMax: return "max";
    case HumanHumanSpace::kOwn: return "own";
    case HumanHumanSpace::kSum: return "sum";
  }
  return "?";
}

const char* human_at_goal_name(HumanAtGoal rule) {
  return rule == HumanAtGoal::kStop ? "stop" : "return";
}

double agent_time_limit(const SimConfig& config, const AgentParams& agent) {
  return config.time_limit_ratio * norm(agent.goal - agent.start) / agent.v_pref +
         config.time_limit_extra;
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
