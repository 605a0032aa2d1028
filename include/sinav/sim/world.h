// The simulator's data: the constant model of an episode (SimConfig + AgentParams, like MuJoCo's
// mjModel) and the changing state (World, like mjData). Agent 0 is always the robot; agents
// 1..n-1 are humans. World is plain, copyable and hashable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/fields.h"
#include "sinav/base/math.h"

namespace sinav {

enum class Kinematics { kUnicycle, kHolonomic };
const NameTable<Kinematics>& kinematics_names();  // unicycle, holonomic
inline const char* kinematics_name(Kinematics k) { return kinematics_names().c_str(k); }

// How a human (or the robot, for the non-learning robot policies) chooses its velocity.
enum class HumanPolicy {
  kOrca,         // ORCA with personal space and cooperation (SPEC §2)
  kStatic,       // stands still; others avoid it
  kOrcaUnaware,  // ORCA against the other humans only: does not see the robot (nor avoid it)
  // Recorded people (ETH/UCY; Scene::tracks holds where they walked):
  kReplay,          // walks its recorded track exactly and sees nobody; others avoid it
  kReplayReactive,  // walks toward its track's next point as its preferred velocity, running
                    // ORCA (personal space, cooperation) against everyone it sees
  kReplayUnaware,   // as kReplayReactive against the other humans only: never sees the robot
};
// orca, static, orca_unaware, replay, replay_reactive, replay_unaware
const NameTable<HumanPolicy>& human_policy_names();

// Constant per-agent parameters for one episode (the hidden state s^h plus the radius).
struct AgentParams {
  Vec2 start;                  // m, initial position
  Vec2 goal;                   // m, goal position p_g
  double radius = 0.3;         // m, disc radius r, > 0
  double v_pref = 1.0;         // m/s, preferred (and maximum) speed, > 0
  double cooperation = 0.5;    // ORCA share of avoidance c in [0, 1]; 0 ignores others
  double r_prox = 0.0;         // m, personal-space radius (surface distance), >= 0
  double start_heading = 0.0;  // rad, initial heading (used by the unicycle robot)
  HumanPolicy policy = HumanPolicy::kOrca;
};

// Which of an agent's fields a visit of its field table covers: every one (the checkpoint's env
// state, the fingerprint of a scene file's agents), or the keys a scene file gives its robot
// (start, goal, radius, v_pref, heading) or a human (start, goal, radius, v_pref, c, r_prox, and
// policy: orca, static or orca_unaware), docs/scenarios.md.
enum class AgentFields { kAll, kSceneRobot, kSceneHuman };
void for_each_field(AgentParams& a, FieldVisitor& v, AgentFields fields = AgentFields::kAll);

// How much personal space a human keeps from another human (SPEC §2: "they react according to
// d_ij >= 0 and thus respect each proxemic radius"). The surface distance human i plans with.
enum class HumanHumanSpace {
  kMax,  // max(r_prox_i, r_prox_j): its own space and the other's
  kOwn,  // r_prox_i: its own space only
  kSum,  // r_prox_i + r_prox_j: both spaces side by side
};

// What a human does once it has reached its goal.
enum class HumanAtGoal {
  kStop,    // stands at its goal and stays in the world as an agent others avoid (SPEC §2)
  kReturn,  // walks back to its start, then to its goal again, and so on
};

// Constant simulator settings; defaults are SPEC §1-2.
struct SimConfig {
  double dt = 0.2;                // s, time step, > 0
  double time_horizon = 5.0;      // s, ORCA tau, > 0
  double neighbor_dist = 10.0;    // m, ORCA considers agents whose centres are closer than this
  double safety_margin = 0.01;    // m, added to the radius ORCA plans with (collisions use the true radius)
  double goal_tolerance = 0.2;    // m, an agent is at its goal when |p - p_g| <= this
  double robot_cooperation = 0.5; // c used by the `orca` robot policy
  int grid_threshold = 64;        // use the uniform grid when there are at least this many agents
  Kinematics kinematics = Kinematics::kUnicycle;
  // How humans treat the robot and what they do at their goals (SPEC §2): the defaults are the
  // calibrated world of docs/calibration.md.
  double human_robot_space = 1.0;    // share of r_prox_i a human keeps from the robot, [0, 1]; 0:
                                     // collision avoidance only, 1: its whole space (SPEC §2's
                                     // first reading; chosen again in docs/learning.md)
  double human_robot_horizon = 5.0;  // s, ORCA tau a human uses against the robot, > 0
  HumanHumanSpace human_human_space = HumanHumanSpace::kMax;
  HumanAtGoal human_at_goal = HumanAtGoal::kReturn;
  // An agent's time limit (SPEC §4): time_limit_ratio |goal - start| / v_pref + time_limit_extra.
  double time_limit_ratio = 2.0;   // >= 0
  double time_limit_extra = 10.0;  // s, >= 0; ratio and extra not both 0

  void validate() const;  // throws std::invalid_argument naming the field and its allowed range
};

// The fields of the `sim` section (fields.h): key, unit, range and meaning, declared once.
void for_each_field(SimConfig& c, FieldVisitor& v);

// Where a recorded person is at every step it is in the scene: present from step first_step to
// first_step + pos.size() - 1, absent before and after (it stands where it appears or left, and
// nobody sees it, collides with it or observes it). An empty track: always present.
struct Track {
  int64_t first_step = 0;
  std::vector<Vec2> pos;  // m, one per step
};

// The constant model of one episode.
struct Scene {
  std::string name;
  SimConfig config;
  std::vector<AgentParams> agents;  // (n), agents[0] is the robot
  double time_limit = 0.0;          // s, robot timeout (SPEC §4)
  std::vector<Track> tracks;        // (n) in a recorded scene, else empty

  int num_agents() const { return static_cast<int>(agents.size()); }
  int num_humans() const { return num_agents() - 1; }
};

// The changing state. Structure of arrays: one column per field.
struct World {
  double time = 0.0;                 // s
  int64_t step = 0;                  // steps taken
  std::vector<Vec2> pos;             // m, (n)
  std::vector<Vec2> vel;             // m/s, (n), velocity applied in the last step
  std::vector<uint8_t> at_goal;      // (n), 1 once the agent has reached its goal
  std::vector<double> path_length;   // m, (n), distance travelled so far
  std::vector<double> arrival_time;  // s, (n), time the agent first reached its goal, -1 before
  std::vector<int32_t> legs;         // (n), targets reached under HumanAtGoal::kReturn (odd: the
                                     // human walks back to its start); 0 under kStop
  double robot_heading = 0.0;        // rad, theta of the unicycle robot

  int num_agents() const { return static_cast<int>(pos.size()); }
};

const NameTable<HumanHumanSpace>& human_human_space_names();  // max, own, sum
const NameTable<HumanAtGoal>& human_at_goal_names();          // stop, return
inline const char* human_human_space_name(HumanHumanSpace rule) {
  return human_human_space_names().c_str(rule);
}
inline const char* human_at_goal_name(HumanAtGoal rule) {
  return human_at_goal_names().c_str(rule);
}

// No episode runs longer than this many steps (at dt = 0.2 s, 5.6 simulated hours): a scene with
// far-away goals or a tiny v_pref ends with a timeout instead of running for years.
constexpr int kMaxEpisodeSteps = 100000;

// The time limit of agent i (the robot's is the episode's, SPEC §4), at most kMaxEpisodeSteps.
double agent_time_limit(const SimConfig& config, const AgentParams& agent);

// Builds the initial World of a scene (positions at the starts, velocities zero).
World initial_world(const Scene& scene);

// Whether agent i is in the scene at `step` (only recorded people come and go).
inline bool agent_present(const Scene& s, int64_t step, int i) {
  if (s.tracks.empty()) return true;
  const Track& t = s.tracks[i];
  return t.pos.empty() ||
         (step >= t.first_step && step - t.first_step < static_cast<int64_t>(t.pos.size()));
}

// Whether agent i follows a recorded track (replay or replay_reactive).
inline bool is_recorded(const Scene& s, int i) {
  return !s.tracks.empty() && !s.tracks[i].pos.empty();
}

// Where agent i is heading now: its goal, or its start on the way back (HumanAtGoal::kReturn).
inline Vec2 current_target(const Scene& s, const World& w, int i) {
  return (w.legs[i] & 1) != 0 ? s.agents[i].start : s.agents[i].goal;
}

// A 64-bit FNV-1a hash of every bit of the world state: the determinism tests compare it.
uint64_t hash_world(const World& world);

// Geometry shared by ORCA, events, rewards and metrics (SPEC §1).
inline double center_distance(const World& w, int i, int j) { return norm(w.pos[i] - w.pos[j]); }
inline double surface_distance(const Scene& s, const World& w, int i, int j) {
  return center_distance(w, i, j) - s.agents[i].radius - s.agents[j].radius;
}

}  // namespace sinav
