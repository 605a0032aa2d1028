// Robot kinematics (SPEC §3) and the robot policies that need no learning.
#pragma once

#include <string>
#include <vector>

#include "sinav/base/name_table.h"
#include "sinav/sim/sim.h"

namespace sinav {

// Maps the policy's normalised action in [-1, 1]^2 to the robot's motion. The action is clipped to
// the box first; it must be finite (callers reject NaN/inf before this).
//   unicycle:  v = v_pref (a0 + 1) / 2,  dtheta = (pi/3) a1,  theta += dtheta, v along theta.
//   holonomic: velocity = v_pref * a, shortened to |velocity| <= v_pref.
RobotMotion robot_motion_from_action(const Scene& scene, const World& world, Vec2 action);

// The normalised action whose motion best follows `desired` (m/s) under the scene's kinematics:
// the unicycle turns as far as it may toward it and drives at the desired velocity's projection
// on its new heading.
Vec2 action_toward(const Scene& scene, const World& world, Vec2 desired);

// Largest heading change per step of the unicycle robot.
constexpr double kMaxTurnPerStep = kPi / 3.0;

enum class BaselinePolicy {
  kOrca,      // the robot avoids like a human, with no personal space
  kStraight,  // full speed straight at the goal
  kStill,     // stands at its start: how often the others walk into a robot that does nothing
  // The planning robots (plan/planners.h), driven by a BaselineDriver (plan/baseline_driver.h):
  kOracle,      // knows the recorded people's future: the earliest collision-free arrival
  kPredictive,  // replans every step, people predicted at their current velocity
  kOracleSeen,  // knows the future of the recorded people it has seen, not who will appear
};

// orca, straight, still, oracle, predictive, oracle_seen ("robot policy" in messages).
const NameTable<BaselinePolicy>& baseline_policy_names();

// The velocity the baseline wants for the robot in this state; the planning robots (oracle,
// predictive, oracle_seen) follow a plan (std::logic_error here).
Vec2 baseline_desired_velocity(BaselinePolicy policy, const Scene& scene, const World& world,
                               AgentScratch& scratch);

}  // namespace sinav
