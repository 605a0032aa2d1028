// Calibration (src/eval/calibration.cc): each world is measured with the crowd alone and with the
// robots that ignore personal space; a rule about the robot leaves the crowd alone unchanged and
// changes what the robots meet.
#include "sinav/eval/calibration.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sinav {
namespace {

CalibrationPlan two_worlds(int episodes) {
  return parse_calibration_plan("episodes: " + std::to_string(episodes) +
                                    "\nseed: 3\nworlds:\n"
                                    "  - {name: keep, about: whole space, "
                                    "set: [sim.human_robot_space=1]}\n"
                                    "  - {name: ignore, about: no space, "
                                    "set: [sim.human_robot_space=0]}\n",
                                "plan.yaml");
}

TEST(Calibration, RobotRulesChangeTheRobotsRowsNotTheCrowdAlone) {
  std::vector<std::string> told;
  const std::vector<CalibrationResult> r =
      run_calibration(two_worlds(4), [&](const std::string& name) { told.push_back(name); });
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(told, (std::vector<std::string>{"keep", "ignore"}));
  // The crowd alone never meets the robot: the same episodes, the same numbers.
  EXPECT_EQ(r[0].crowd.human_human_violations, r[1].crowd.human_human_violations);
  EXPECT_EQ(r[0].crowd.distance_ratio_human.mean, r[1].crowd.distance_ratio_human.mean);
  EXPECT_EQ(r[0].crowd.episodes, 4);
  // Humans that keep no space from a straight robot let it into their spaces more often.
  EXPECT_GT(r[1].straight.proxemic_violations, r[0].straight.proxemic_violations);
  EXPECT_GT(r[0].humans, 0);
  EXPECT_FALSE(r[0].probes.empty());
  const std::string md = calibration_markdown(two_worlds(4), r);
  EXPECT_NE(md.find("keep"), std::string::npos);
  EXPECT_NE(md.find("ignore"), std::string::npos);
}

// A bad override in any world fails when the plan is read, naming its line and the world (it
// used to wait until the worlds before it had run their episodes).
TEST(Calibration, AnInvalidWorldIsNamedWhenThePlanIsRead) {
  try {
    parse_calibration_plan(
        "episodes: 1\nworlds:\n  - {name: fine}\n  - {name: bad, set: [sim.human_robot_space=3]}\n",
        "plan.yaml");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("plan.yaml:4"), std::string::npos) << what;
    EXPECT_NE(what.find("calibration world 'bad'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sinav
