// A robot without learning through an episode (include/sinav/plan/baseline_driver.h): the
// planning robots plan when their knowledge changes, not more.
#include "sinav/plan/baseline_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "fixtures.h"
#include "sinav/env/episode.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

// The plans a driver makes through one episode of the scene.
int64_t plans_in_episode(const Scene& scene, BaselinePolicy policy) {
  SimWorkspace ws;
  BaselineDriver driver(policy);
  run_baseline_episode(scene, driver, ws);
  return driver.plans_made();
}

// The seen-oracle plans again only when its knowledge changes (or its plan ended hemmed in): once
// when nobody appears, twice when one person appears on the way; the predictive robot every step.
TEST(BaselineDriver, PlansAgainOnlyWhenTheKnowledgeChanges) {
  const Scene present = test::head_on_walker(Kinematics::kHolonomic);
  EXPECT_EQ(plans_in_episode(present, BaselinePolicy::kOracleSeen), 1);
  Scene later = present;
  later.tracks[1].first_step = 12;
  EXPECT_EQ(plans_in_episode(later, BaselinePolicy::kOracleSeen), 2);
  EXPECT_EQ(plans_in_episode(later, BaselinePolicy::kOracle), 1);
  SimWorkspace ws;
  const EpisodeLedger predictive = run_baseline_episode(later, BaselinePolicy::kPredictive, ws);
  ASSERT_EQ(predictive.end, EpisodeEnd::kSuccess);
  EXPECT_EQ(plans_in_episode(later, BaselinePolicy::kPredictive),
            std::llround(predictive.robot_time / later.config.dt));
}

}  // namespace
}  // namespace sinav
