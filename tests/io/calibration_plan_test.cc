// Calibration plans (src/io/calibration_plan.cc): the documented keys and their defaults; a
// mistake names the file and line.
#include "sinav/io/calibration_plan.h"

#include <gtest/gtest.h>

#include <string>

#include "error_of.h"

namespace sinav {
namespace {

using test::error_of;

TEST(CalibrationPlan, ReadsWorldsAndDefaults) {
  const CalibrationPlan p = parse_calibration_plan(
      "worlds:\n  - name: a\n    about: one\n    set: [sim.human_robot_space=0]\n"
      "    circle_set: [scenario.goals=uniform]\n  - {name: b}\n",
      "plan.yaml");
  EXPECT_EQ(p.episodes, 100);
  EXPECT_EQ(p.seed, 1000u);
  ASSERT_EQ(p.worlds.size(), 2u);
  EXPECT_EQ(p.worlds[0].about, "one");
  EXPECT_EQ(p.worlds[0].set, std::vector<std::string>{"sim.human_robot_space=0"});
  EXPECT_EQ(p.worlds[0].circle_set, std::vector<std::string>{"scenario.goals=uniform"});
  EXPECT_TRUE(p.worlds[1].set.empty());
}

// Seeds are 0 to 2^64 - 1, as everywhere else (they stopped at 2^30).
TEST(CalibrationPlan, SeedsSpanSixtyFourBits) {
  EXPECT_EQ(parse_calibration_plan("seed: 18446744073709551615\nworlds: [{name: a}]\n", "p.yaml")
                .seed,
            18446744073709551615ull);
  EXPECT_NE(error_of([] {
              parse_calibration_plan("seed: -1\nworlds: [{name: a}]\n", "p.yaml");
            }).find("expected a seed"),
            std::string::npos);
}

TEST(CalibrationPlan, MistakesNameTheLine) {
  EXPECT_NE(error_of([] {
              parse_calibration_plan("worlds:\n  - {name: a}\n  - {name: a}\n", "p.yaml");
            }).find("appears twice"),
            std::string::npos);
  EXPECT_EQ(error_of([] {
              parse_calibration_plan("worlds: [{name: a}]\nwordls: []\n", "p.yaml");
            }).rfind("p.yaml:2: unknown key 'wordls'", 0),
            0u);
  // A missing list escaped as yaml-cpp's "invalid node; first invalid key" (found by this test).
  EXPECT_EQ(error_of([] { parse_calibration_plan("episodes: 5\n", "p.yaml"); }),
            "p.yaml:1: key 'worlds': must be a non-empty list of worlds");
  EXPECT_NE(error_of([] { parse_calibration_plan("episodes: 0\nworlds: [{name: a}]\n", "p.yaml"); })
                .find("p.yaml:1"),
            std::string::npos);
}

}  // namespace
}  // namespace sinav
