// A safety shield for any robot policy (docs/recorded.md): the policy's action is kept when the
// robot, keeping it for kShieldPolicyHoldSeconds and then holding some action of the escape's
// fan, stays clear of the people foreseen at constant velocity for the next kShieldTestHorizon
// seconds (plan/escape.h); otherwise the shield takes the predictive robot's next move (its plan
// to the goal through the predicted people; a unicycle turns toward it), or the escape from that
// move when the robot cannot follow it clear. The shield does not learn and does not know
// personal spaces; it acts only when it vetoes. Used around a policy in evaluation
// (eval/shielded_policy.h) and inside the env in training (env.shield).
#pragma once

#include <cstdint>

#include "sinav/plan/escape.h"
#include "sinav/sim/world.h"

namespace sinav {

// s: how long the veto test lets the policy keep its action before the escape (a test of one
// step passes actions whose escape is gone a few steps later).
constexpr double kShieldPolicyHoldSeconds = 0.6;

// s: how far ahead the veto test looks; shorter than the predictive robot's plan.
constexpr double kShieldTestHorizon = kEscapeHorizon;

// Whether the shield vetoes the action `wanted` (the env's action box) in this world; if it does,
// *replacement is the action it takes instead. Adds what it cost, counted in operations
// (foreseen positions tested, the plan's RobotPlan::work), to *work when given: bounded by the
// crowd's size and the planner's window, not by the scene's distances.
bool shield_veto(const Scene& scene, const World& world, Vec2 wanted, double policy_hold_seconds,
                 Vec2* replacement, int64_t* work = nullptr);

// The shield's measure of an action: for how many steps of the test's horizon the robot stays
// clear of the foreseen people, holding `first` for `hold_seconds` (at least one step) and then
// the fan's best action. The horizon itself: the shield keeps the action (when `first` is the
// policy's).
int shield_clear_steps(const Scene& scene, const World& world, Vec2 first, double hold_seconds);

}  // namespace sinav
