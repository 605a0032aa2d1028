#include "sinav/plan/safety_shield.h"

#include <algorithm>
#include <cmath>

#include "sinav/plan/planners.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

int hold_steps(const Scene& scene, double hold_seconds) {
  return std::max(1, static_cast<int>(std::lround(hold_seconds / scene.config.dt)));
}

}  // namespace

int shield_clear_steps(const Scene& scene, const World& world, Vec2 first, double hold_seconds) {
  int64_t work = 0;
  return most_clear_steps(scene, world, foresee(scene, world, kShieldTestHorizon, &work), first,
                          hold_steps(scene, hold_seconds), &work);
}

bool shield_veto(const Scene& scene, const World& world, Vec2 wanted, double policy_hold_seconds,
                 Vec2* replacement, int64_t* work) {
  int64_t unused = 0;
  if (work == nullptr) work = &unused;
  const Foresight f = foresee(scene, world, kShieldTestHorizon, work);
  if (most_clear_steps(scene, world, f, wanted, hold_steps(scene, policy_hold_seconds), work) ==
      f.steps) {
    return false;
  }
  // Vetoed: the predictive robot's next move, a way to the goal through the predicted people. The
  // plan is holonomic: a unicycle may not be able to follow its move clear of the foresight (it
  // cannot step sideways or back), and then it escapes.
  const RobotPlan plan = plan_predictive(scene, world);
  *work += plan.work;
  const Vec2 planned = action_toward(scene, world, plan_desired_velocity(plan, scene, world));
  *replacement = escape_action(scene, world, f, planned, work);
  return true;
}

}  // namespace sinav
