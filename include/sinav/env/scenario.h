// Scenarios (SPEC §4): how an episode's agents are placed and parameterised. A closed set of
// kinds held in a std::variant (generators, scene files, recorded scenes, mixtures), each drawn
// by make_scene; one seed fixes a scene. Their names are the catalogue's
// (io/scenario_catalogue.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sinav/env/recording.h"
#include "sinav/plan/planners.h"
#include "sinav/sim/world.h"

namespace sinav {

// The human parameter distribution of the random scenarios (SPEC §2).
struct HumanDistribution {
  double v_pref_min = 0.5, v_pref_max = 1.0;          // m/s
  double cooperation_min = 0.3, cooperation_max = 0.7;  // c
  double r_prox_min = 0.0, r_prox_max = 0.8;          // m
  double radius = 0.3;                                // m
  // Share of the humans who do not see the robot (HumanPolicy::kOrcaUnaware: they avoid each
  // other, never the robot), drawn per human; 0: everyone sees it (SPEC §2).
  double unaware_share = 0.0;
};

struct RobotSpec {
  double radius = 0.3;  // m
  double v_pref = 1.0;  // m/s
};

enum class ProxemicMode {
  kHomogeneous,    // one r_prox for every human (HO)
  kHeterogeneous,  // one r_prox per human (HE)
  kMixed,          // HO or HE with probability 1/2 each (the training distribution)
};

// Where the circle crossing's goals lie (SPEC §4; the paper: "uniformly sampled start and end
// positions").
enum class CircleGoals {
  kAntipodal,  // the start's antipode plus uniform noise (CrowdNav's)
  kUniform,    // a uniform point on the circle, at least min_goal_distance from the start
};

struct CircleCrossing {
  int num_humans = 7;
  double radius = 4.0;                // m; grows when the agents do not fit (see docs/scenarios.md)
  CircleGoals goals = CircleGoals::kUniform;  // calibrated (docs/calibration.md)
  double goal_noise = 0.5;            // m, antipodal: goal = antipode + U[-noise, noise] per axis
  double min_goal_distance = 4.0;     // m, uniform: |goal - start| >= this (<= 2 radius)
  double min_separation = 1.0;        // m, between any two starts and any two goals
  ProxemicMode proxemics = ProxemicMode::kMixed;
};

// A pedestrian zone: the robot walks 10 m along the x axis past two humans. Deterministic.
//   walking (passing_*): they come the other way, one after the other, slightly off the axis;
//   standing (standing_*): they stand talking across the robot's path and barely move (0.1 m/s),
//     so they cannot simply give way (Fig. 6's contrast in a world where walking humans do).
// pedestrian_zone draws both layouts at random (random_layout; docs/scenarios.md): a walking or a
// standing pair (1/2 each) at random places along the robot's 10 m, with the humans' speeds,
// cooperation and personal spaces (HO or HE, 1/2 each) from the humans' distribution — the
// benchmark's situations as training episodes (docs/adaptation.md).
struct Passing {
  double r_prox = 0.8;  // m, both humans (the first one's when r_prox_second is set)
  bool standing = false;
  std::optional<double> r_prox_second;  // m, the second human's (the adaptation benchmark's
                                        // mixed pairs, eval/adaptation.h)
  bool random_layout = false;           // pedestrian_zone
};

// CrowdNav's square crossing: humans start and end on opposite halves of a square.
struct SquareCrossing {
  int num_humans = 7;
  double width = 10.0;          // m
  double min_separation = 1.0;  // m
};

// A fixed scene from a YAML file (io/scenario_yaml.h reads it): its agents and time limit. Its
// `sim` section became the spec's SimConfig (ScenarioSpec::sim, the one a scene is made with).
struct FileScenario {
  std::string path;
  std::vector<AgentParams> agents;  // agents[0] is the robot
  double time_limit = 0.0;          // s, 0: the default (agent_time_limit)
};

// Recorded people (ETH/UCY, io/eth_ucy.h names the scenes): an episode is a time window of one
// of the scene's recordings, the robot walking straight across the crowd's main direction, from
// a start to a goal nobody passes near in the window. docs/recorded.md gives the rule.
struct RecordedScene {
  std::vector<std::string> files;  // the recordings' files: data/eth_ucy/FILE.txt
  std::vector<std::shared_ptr<const Recording>> recordings;  // read from them (io/eth_ucy.h)
  HumanPolicy people = HumanPolicy::kReplay;  // kReplay or kReplayReactive
  double min_path = 6.0;    // m, the robot's start-goal distance, at least
  double max_path = 12.0;   // m, at most
  double clearance = 1.0;   // m, nobody's centre this close to the start or goal in the window
  int max_people = 0;       // the most people in one frame of any recording (scenario_num_humans)
  // s: people who enter or leave at the camera view's edge walk this long beyond it, 0 = the
  // recording as it is; the recordings hold these walks (io/eth_ucy.h builds them).
  double walks_beyond_view = 3.0;
};

struct ScenarioSpec;

// Several scenarios, one drawn per episode with probability weight / sum of weights (its name:
// `circle_crossing*3+hotel+univ`, io/scenario_yaml.h). Each part is built with the mixture's own
// humans distribution, robot and sim settings (its part's are ignored), so one config describes
// them all. For training across scenes, e.g. recorded ones with the circle crossing
// (docs/recorded.md). At most one part is a circle or square crossing (its keys are the
// mixture's); no part is a mixture or a scene file.
struct ScenarioMixture {
  std::vector<ScenarioSpec> parts;  // complete below; used only after ScenarioSpec is
  std::vector<double> weights;      // > 0, one per part
};

using ScenarioKind = std::variant<CircleCrossing, Passing, SquareCrossing, FileScenario,
                                  RecordedScene, ScenarioMixture>;

struct ScenarioSpec {
  std::string name;
  ScenarioKind kind;
  HumanDistribution humans;
  RobotSpec robot;
  SimConfig sim;
};

// The scenario's `Kind`: its own kind, or the first mixture part of that kind; nullptr if none.
// (A mixture's circle or square part carries the keys scenario.humans, goals, ... of the config.)
template <class Kind>
const Kind* find_kind(const ScenarioSpec& spec) {
  if (const auto* k = std::get_if<Kind>(&spec.kind)) return k;
  if (const auto* m = std::get_if<ScenarioMixture>(&spec.kind)) {
    for (const ScenarioSpec& part : m->parts) {
      if (const auto* k = std::get_if<Kind>(&part.kind)) return k;
    }
  }
  return nullptr;
}
template <class Kind>
Kind* find_kind(ScenarioSpec& spec) {
  return const_cast<Kind*>(find_kind<Kind>(static_cast<const ScenarioSpec&>(spec)));
}

// Whether the scenario draws (some of) its episodes from recordings: a recorded scene, or a
// mixture with one. Their crowds change size, so a policy sees their closest people only.
inline bool has_recorded_part(const ScenarioSpec& spec) { return find_kind<RecordedScene>(spec); }

// The number of humans of the scenario's circle or square crossing (what `scenario.humans`
// sets), or -1 when it has none.
int scenario_generated_humans(const ScenarioSpec& spec);

// Sets the number of humans of the scenario's circle or square crossing; false when it has none.
bool set_scenario_generated_humans(ScenarioSpec& spec, int humans);

// The number of humans the scenario makes (a recorded scene: the most people at once).
int scenario_num_humans(const ScenarioSpec& spec);

// Who the scenario's people are, for the oracles (plan/planners.h): of a mixture the least replayed
// part's (replayed, then reactive, then simulated), whose name goes to *part.
ScenePeople scenario_people(const ScenarioSpec& spec, std::string* part);

// The robot's preferred speed (m/s): a scene file's robot, or scenario.robot.v_pref.
double scenario_robot_v_pref(const ScenarioSpec& spec);

// Draws one scene. Every random draw comes from `seed`.
// The largest crowd of a scenario or a scene file.
constexpr int kMaxHumans = 4096;

Scene make_scene(const ScenarioSpec& spec, uint64_t seed);

// One episode of a recorded scene (make_scene's part for RecordedScene; docs/scenarios.md).
class Rng;
Scene build_recorded_scene(const ScenarioSpec& spec, const RecordedScene& scene, Rng& rng);

// The robot's time limit in `scene`: its own `time_limit` if set, else agent_time_limit; never
// more than kMaxEpisodeSteps steps.
double episode_time_limit(const Scene& scene);

}  // namespace sinav
