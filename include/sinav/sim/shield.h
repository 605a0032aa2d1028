// A safety shield for any robot policy (docs/recorded.md): the policy's action is kept when the
// robot, keeping it for 0.6 s (kShieldPolicyHoldSeconds) and then holding some action of a fixed
// fan, stays clear of the people predicted at constant velocity for the next kShieldTestHorizon
// seconds (the predictive robot's clearance, sim/oracle.h); otherwise the shield takes the
// predictive robot's next move (its plan to the goal through the predicted people; a unicycle turns
// toward it; when the unicycle cannot follow that move clear, the fan's action that stays clear
// longest). The shield does not learn and does not know personal spaces; it acts only when it
// vetoes. Used around a policy in evaluation (eval/shield.h) and inside the env in training
// (env.shield).
#pragma once

#include <cstdint>

#include "sinav/sim/world.h"

namespace sinav {

// How long the veto test lets the policy keep its action before the escape. A policy's actions
// change slowly, and a test of one step passed actions whose escape was gone a few steps later
// (the robot dawdling while someone closed in). 0.6 s, chosen on evaluation seeds 7 and 8 with
// the five circle-trained SI models: collisions on the five recorded scenes 27.6 / 34.0 with one
// step, 19.8 / 25.4 with 0.4 s, 18.8 / 22.2 with 0.6 s, 17.8 / 21.6 with 1 s, which cost more
// proxemic entries in the circle crossing (docs/recorded.md).
constexpr double kShieldPolicyHoldSeconds = 0.6;

// How far ahead the veto test looks. Shorter than the predictive robot's plan (kPredictHorizon,
// 3 s): a 3 s test vetoes far more in the circle crossing, where people give way (proxemic entries
// 45 against 33 on seed 7); a 1.6 s one lets twice the collisions through among recorded people.
constexpr double kShieldTestHorizon = 2.0;

// Whether the shield vetoes the action `wanted` (the env's action box) in this world; if it does,
// *replacement is the action it takes instead. Adds what it cost, counted in operations
// (predicted positions tested, the plan's OraclePlan::work), to *work when given: bounded by the
// crowd's size and the planner's window, not by the scene's distances.
bool shield_veto(const Scene& scene, const World& world, Vec2 wanted, double policy_hold_seconds,
                 Vec2* replacement, int64_t* work = nullptr);

// The shield's measure of an action: for how many steps of the test's horizon
// (kShieldTestHorizon) the robot stays clear of the people predicted at constant velocity,
// holding `first` for `hold_seconds` (at least one step) and then the fan's best action. The
// horizon itself: the shield keeps the action (when `first` is the policy's).
int shield_clear_steps(const Scene& scene, const World& world, Vec2 first, double hold_seconds);

}  // namespace sinav
