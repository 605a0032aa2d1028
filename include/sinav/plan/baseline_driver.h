// Any robot without learning through an episode (`sinav simulate`, `sinav eval --policy orca`):
// the stateless ones of sim/robot.h, and the planning robots with their plans — the oracle's made
// at step 0 of every episode, the predictive robot's every step, the seen-oracle's whenever
// someone appears.
#pragma once

#include <cstdint>

#include "sinav/plan/crossing_search.h"
#include "sinav/sim/robot.h"

namespace sinav {

// One robot through one episode at a time (a new episode starts at step 0); the planners' errors
// are thrown from desired_velocity.
class BaselineDriver {
 public:
  explicit BaselineDriver(BaselinePolicy policy) : policy_(policy) {}
  Vec2 desired_velocity(const Scene& scene, const World& world);
  // Plans made since construction (the planning robots; 0 for the others), and their work
  // (RobotPlan::work) summed.
  int64_t plans_made() const { return plans_made_; }
  int64_t plan_work() const { return plan_work_; }

 private:
  void count_plan() {
    ++plans_made_;
    plan_work_ += plan_.work;
  }

  BaselinePolicy policy_;
  AgentScratch scratch_;
  RobotPlan plan_;
  int64_t plans_made_ = 0;
  int64_t plan_work_ = 0;
};

}  // namespace sinav
