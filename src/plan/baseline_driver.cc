#include "sinav/plan/baseline_driver.h"

#include "sinav/plan/planners.h"

namespace sinav {

Vec2 BaselineDriver::desired_velocity(const Scene& scene, const World& world) {
  if (policy_ == BaselinePolicy::kOracle) {
    if (world.step == 0) {
      plan_ = plan_oracle(scene);
      count_plan();
    }
  } else if (policy_ == BaselinePolicy::kPredictive) {
    plan_ = plan_predictive(scene, world);
    count_plan();
  } else if (policy_ == BaselinePolicy::kOracleSeen) {
    // Its knowledge changes only when someone appears: the plan made then stays the best, unless
    // it ended hemmed in short of the goal (from a later step a way may open).
    const bool stuck = !plan_.arrives && world.step + 1 - plan_.first_step >=
                                             static_cast<int64_t>(plan_.positions.size());
    if (world.step == 0 || someone_appeared(scene, plan_.first_step, world.step) || stuck) {
      plan_ = plan_oracle_seen(scene, world);
      count_plan();
    }
  } else {
    return baseline_desired_velocity(policy_, scene, world, scratch_);
  }
  return plan_desired_velocity(plan_, scene, world);
}

}  // namespace sinav
