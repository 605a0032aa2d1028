// Three planning robots (docs/recorded.md), each a search_crossing (plan/crossing_search.h) among
// the people as it knows them. Among recorded people who replay their tracks the future is known:
// the oracle searches once for the earliest collision-free arrival, and its timeouts count the
// episodes no robot of the same speed could cross without a collision, the floor a learned robot
// is judged against. The seen-oracle knows the future only of the people who have appeared, so
// its collisions are those that perfect prediction of the people in view leaves. The predictive
// robot knows only the present: it replans every step with people predicted at their current
// velocity (plan/prediction.h), what a robot with a constant-velocity prediction can do; the
// safety shield (plan/safety_shield.h) takes its plan's next move when it vetoes an action.
#pragma once

#include <cstdint>
#include <string>

#include "sinav/plan/crossing_search.h"
#include "sinav/sim/world.h"

namespace sinav {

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

// The oracle's one plan, for the whole episode from step 0 (it costs one band, the path plus
// 4 m, 8 m wide, per step of the episode). Throws as check_oracle_applies for the scene.
RobotPlan plan_oracle(const Scene& scene);

// The seen-oracle's plan from the robot's position now, among the recorded people who have
// appeared by this step, each at its recorded future; nobody who appears later is known.
// Replanned whenever someone appears (and when a plan ended hemmed in short of the goal), so a
// person who appears on or next to the robot hits it. Throws as plan_oracle.
RobotPlan plan_oracle_seen(const Scene& scene, const World& world);
// Whether a recorded person appeared after step `after` and by step `until` (after < first_step
// <= until): someone a plan made at `after` does not know.
bool someone_appeared(const Scene& scene, int64_t after, int64_t until);

// The predictive robot's plan from the robot's position now: searched to the prediction's horizon
// with the growing clearance (or, when no way keeps it, with kPlanClearance if that finds one or
// stays clear longer), then a straight line to the goal. Hemmed in even so, its one move is the
// escape (plan/escape.h) from backing away, at full speed, from the person foreseen nearest. The
// plan is holonomic; a unicycle follows it by turning toward its next position (action_toward), and
// replanning every step corrects what it could not follow.
RobotPlan plan_predictive(const Scene& scene, const World& world);

// The velocity that takes the robot from where it is now to the plan's next position; zero once
// the plan has ended.
Vec2 plan_desired_velocity(const RobotPlan& plan, const Scene& scene, const World& world);

}  // namespace sinav
