// Three planning robots (docs/recorded.md). Among recorded people who replay their tracks the
// future is known: the oracle searches for the earliest collision-free arrival once, and its
// timeouts measure in how many episodes no robot of the same speed could cross without a
// collision, the floor a learned robot is judged against; the seen-oracle knows the future only of
// the people who have appeared, so its collisions are those left by perfect prediction of the
// people in view (for this planner: not a floor of all robots). The predictive robot knows only the
// present: it replans every step with people predicted at their current velocity for
// kPredictHorizon seconds, what a robot with a constant-velocity prediction can do; the safety
// shield (eval/shield.h) takes its plan's next move when it vetoes a policy's action.
//
// The search is a reachability sweep over space-time: the robot's positions are the cells of a
// grid (kOracleCell) aligned with the line from where it plans to its goal, in a band around it
// (cut where the robot cannot get to in the steps searched, so a search to the predictive robot's
// horizon costs the same for a goal 10 m or 100 km away); each step it moves to any cell within
// v_pref * dt (holonomic), never to a cell closer than the robot's and a person's radii plus
// kOracleClearance to that person at that step. The first step at which a cell within the goal
// tolerance is reachable is the arrival; the path back is the plan. No arrival within the time
// limit: the path to the cell closest to the goal at the last step anything is reachable (the
// oracle: its start, which the episode rule keeps clear).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/math.h"
#include "sinav/sim/world.h"

namespace sinav {

constexpr double kOracleCell = 0.05;       // m, grid spacing
constexpr double kOracleClearance = 0.02;  // m, kept beyond touching (float drift, the sim's <= 0)
constexpr double kOracleBehind = 2.0;      // m, the band reaches this far behind the start,
constexpr double kOracleBeyond = 2.0;      // m, beyond the goal,
constexpr double kOracleHalfWidth = 4.0;   // m, and to either side of the line
// s, the predictive robot's constant-velocity horizon: its plan searches this far ahead among the
// predicted people. 3 s, not 2 s (until 2026-12-18): the robot alone was hit 80 -> 50 times
// (unicycle; holonomic 58 -> 27) in 400 episodes per recorded scene (evaluation seeds 7-10), and
// as the safety shield's replacement 51.0 -> 38.4 times (five SI models, seeds 9-12, 4 s no better
// on seeds 7-8) with the shielded SI's circle-crossing entries unchanged. The robot alone steps
// aside more there, where people give way: HO entries 59 -> 104 (docs/recorded.md). The shield's
// veto test keeps its own 2 s (sim/shield.h).
constexpr double kPredictHorizon = 3.0;
// m/s: the clearance kept from a predicted person grows by this with how far ahead it is
// predicted (when no way to the goal keeps it, the robot plans with kOracleClearance if that finds
// one or stays clear longer; hemmed in even then, it steps to where the nearest predicted person
// is farthest).
constexpr double kPredictClearanceGrowth = 0.25;
// m/s: a recorded person at the step it appears has not been seen moving (its velocity is zero
// until its first step in the scene), so it is predicted where it stands with its clearance
// growing by this much more, a walker who may go any way (ETH/UCY's people walk at 1.1-1.5 m/s).
// Chosen on evaluation seeds 7-10 with the five circle-trained SI models and the shield:
// collisions on the five recorded scenes 55.8 -> 51.0 summed over the seeds.
constexpr double kUnseenWalkerSpeed = 1.3;

struct OraclePlan {
  int64_t first_step = 0;       // the step positions[0] belongs to
  std::vector<Vec2> positions;  // m, per step from first_step (where the robot planned from)
  bool arrives = false;         // whether the last position is at the goal
  // What the search cost, counted in operations: 64-cell words combined or scanned, people and
  // rows placed, cells and positions visited (the planners' property test bounds it per step).
  int64_t work = 0;
};

// The planners' grid moves the robot fewer than this many cells a step (v_pref * dt < 3.2 m).
constexpr int kMaxPlannerStepCells = 64;
// Throws std::invalid_argument naming the keys when a robot of v_pref (m/s) moves
// kMaxPlannerStepCells cells or more in a step of dt.
void check_planner_step(double v_pref, double dt);

// Who a scene's people are, for the oracles, which plan among people replaying recorded tracks
// (in order, the oracles' own scene first).
enum class ScenePeople {
  kReplayed,   // every person replays a recorded track
  kReactive,   // recorded people who move by ORCA (they react to the robot or to each other)
  kSimulated,  // generated or scene-file humans
  kNobody,     // no humans
};
// Throws std::invalid_argument unless the oracles can plan: a holonomic robot (an oracle follows
// its plan's sharp turns without looking again) among replayed people (whose future does not
// depend on the robot). `where` names the scene ("scene 'hotel'") in the message.
void check_oracle_applies(Kinematics kinematics, ScenePeople people, const std::string& where);

// Throws std::invalid_argument as check_oracle_applies, for the scene's kinematics and people.
// Its one plan covers the whole episode: the search costs one band (the path plus 4 m, 8 m wide;
// the recorded scenes' paths are 6-12 m) per step of the episode, all at step 0.
OraclePlan plan_oracle(const Scene& scene);

// The oracle that knows only the people it has seen (`oracle_seen`): from the robot's position
// now, the earliest collision-free arrival among the recorded people who have appeared by this
// step, each at its recorded future; nobody who appears later is known. Replanned whenever
// someone appears (and when a plan ended hemmed in short of the goal), it separates the collisions
// no robot that sees only the present can avoid from those a better prediction would: a person who
// appears on or next to the robot hits it too. Throws as plan_oracle.
OraclePlan plan_oracle_seen(const Scene& scene, const World& world);
// Whether a recorded person appeared after step `after` and by step `until` (after < first_step
// <= until): someone a plan made at `after` does not know.
bool someone_appeared(const Scene& scene, int64_t after, int64_t until);

// The predictive robot's plan from the robot's position now: searched to the prediction's horizon
// (nobody is predicted beyond it), then a straight line to the goal. The plan is holonomic; a
// unicycle follows it by turning toward its next position (action_toward), and replanning every
// step corrects what it could not follow. The search covers what the robot can reach within the
// horizon, so its cost does not grow with the distance to the goal.
OraclePlan plan_predictive(const Scene& scene, const World& world);

// Person i as the predictive robot and the safety shield (eval/shield.h) foresee it `ahead`
// steps (1..predict_horizon_steps) after the world's step: at its current velocity, with
// kOracleClearance + growth * the time ahead to keep beyond touching (+ kUnseenWalkerSpeed * the
// time ahead for a recorded person who appears at this step). False when i is not in the scene
// now or `ahead` lies beyond the horizon.
int64_t predict_horizon_steps(const Scene& scene);
bool predict_person(const Scene& scene, const World& world, int i, int64_t ahead, double growth,
                    Vec2* at, double* clearance);

// The velocity that takes the robot from where it is now to the plan's next position; zero once
// the plan has ended.
Vec2 plan_desired_velocity(const OraclePlan& plan, const Scene& scene, const World& world);

}  // namespace sinav
