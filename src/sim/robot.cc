#include "sinav/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinav {

RobotMotion robot_motion_from_action(const Scene& scene, const World& world, Vec2 action) {
  const double v_pref = scene.agents[0].v_pref;
  const Vec2 a{std::clamp(action.x, -1.0, 1.0), std::clamp(action.y, -1.0, 1.0)};
  RobotMotion m;
  if (scene.config.kinematics == Kinematics::kUnicycle) {
    const double v = v_pref * (a.x + 1.0) * 0.5;
    m.heading = wrap_angle(world.robot_heading + kMaxTurnPerStep * a.y);
    m.velocity = Vec2{std::cos(m.heading), std::sin(m.heading)} * v;
  } else {
    m.velocity = a * v_pref;
    const double speed = norm(m.velocity);
    if (speed > v_pref) m.velocity = m.velocity * (v_pref / speed);
    m.heading = speed > 0.0 ? std::atan2(m.velocity.y, m.velocity.x) : world.robot_heading;
  }
  return m;
}

Vec2 action_toward(const Scene& scene, const World& world, Vec2 desired) {
  const double v_pref = scene.agents[0].v_pref;
  if (scene.config.kinematics == Kinematics::kHolonomic) return desired / v_pref;
  const double speed = norm(desired);
  if (speed <= 1e-12) return {-1.0, 0.0};  // stop, keep the heading
  const double diff = wrap_angle(std::atan2(desired.y, desired.x) - world.robot_heading);
  const double turn = std::clamp(diff, -kMaxTurnPerStep, kMaxTurnPerStep);
  const double v = std::clamp(speed * std::cos(diff - turn), 0.0, v_pref);
  return {2.0 * v / v_pref - 1.0, turn / kMaxTurnPerStep};
}

const NameTable<BaselinePolicy>& baseline_policy_names() {
  static const NameTable<BaselinePolicy> names(
      "robot policy", {"orca", "straight", "still", "oracle", "predictive", "oracle_seen"});
  return names;
}

Vec2 baseline_desired_velocity(BaselinePolicy policy, const Scene& scene, const World& world,
                               AgentScratch& scratch) {
  switch (policy) {
    case BaselinePolicy::kStill:
      return {};
    case BaselinePolicy::kStraight:
      return preferred_velocity(scene, world, 0);
    case BaselinePolicy::kOrca:
      return orca_agent_velocity(scene, world, 0, nullptr, scratch);
    case BaselinePolicy::kOracle:
    case BaselinePolicy::kPredictive:
    case BaselinePolicy::kOracleSeen:
      break;
  }
  throw std::logic_error("a planning robot follows a plan: drive it with a BaselineDriver");
}

}  // namespace sinav
