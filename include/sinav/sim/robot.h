// Robot kinematics (SPEC §3) and the robot policies that need no learning.
#pragma once

#include <string>
#include <vector>

#include "sinav/sim/oracle.h"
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
  kOracle,    // knows the recorded people's future: the earliest collision-free arrival (oracle.h)
  kPredictive,  // replans every step, people predicted at their current velocity (oracle.h)
  kOracleSeen,  // knows the future of the recorded people it has seen, not who will appear
};

const std::vector<std::string>& baseline_policy_names();
// Throws std::invalid_argument listing the valid names.
BaselinePolicy parse_baseline_policy(const std::string& name);

// The velocity the baseline wants for the robot in this state; the planning robots (oracle,
// predictive, oracle_seen) need a BaselineDriver (std::logic_error here).
Vec2 baseline_desired_velocity(BaselinePolicy policy, const Scene& scene, const World& world,
                               AgentScratch& scratch);

// A baseline through an episode: the stateless ones above, the oracle's plan made at step 0 of
// every episode, the predictive robot's every step, the seen-oracle's whenever someone appears
// (the planners' errors are thrown from here).
class BaselineDriver {
 public:
  explicit BaselineDriver(BaselinePolicy policy) : policy_(policy) {}
  Vec2 desired_velocity(const Scene& scene, const World& world);
  // Plans made since construction (the planning robots; 0 for the others), and their work
  // (OraclePlan::work) summed.
  int64_t plans_made() const { return plans_made_; }
  int64_t plan_work() const { return plan_work_; }

 private:
  void count_plan() {
    ++plans_made_;
    plan_work_ += plan_.work;
  }

  BaselinePolicy policy_;
  AgentScratch scratch_;
  OraclePlan plan_;
  int64_t plans_made_ = 0;
  int64_t plan_work_ = 0;
};

}  // namespace sinav
