// The drawing helpers (src/viz/draw.cc): output format by extension, axis steps, the palettes.
#include "viz/draw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace sinav::viz {
namespace {

TEST(Draw, FormatFollowsTheExtensionInAnyCase) {
  EXPECT_EQ(format_from_path("a/b.png"), Format::kPng);
  EXPECT_EQ(format_from_path("FIG.SVG"), Format::kSvg);
  EXPECT_EQ(format_from_path("x.Pdf"), Format::kPdf);
  try {
    format_from_path("fig.jpg");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(".png, .svg, .pdf"), std::string::npos) << e.what();
  }
}

TEST(Draw, NiceStepIsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2'000'000.0, 4), 500'000.0);
  EXPECT_DOUBLE_EQ(nice_step(0.9, 10), 0.1);
  EXPECT_DOUBLE_EQ(nice_step(0.0, 5), 1.0);  // degenerate ranges do not loop or divide by 0
  EXPECT_DOUBLE_EQ(nice_step(NAN, 5), 1.0);
}

TEST(Draw, HumanColoursCycleAndAvoidTheRobotsAndTheViolationsColours) {
  std::set<std::tuple<double, double, double>> seen;
  for (int i = 0; i < 10; ++i) {
    const Rgb c = human_color(i);
    seen.insert({c.r, c.g, c.b});
    EXPECT_FALSE(c.r == kRobotColor.r && c.g == kRobotColor.g && c.b == kRobotColor.b);
    EXPECT_FALSE(c.r > 0.8 && c.g < 0.2 && c.b < 0.2) << "red is for violations";
  }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(human_color(10).r, human_color(0).r);
  EXPECT_EQ(human_color(-1).g, human_color(9).g);
}

TEST(Draw, TenCurvesGetTenColours) {
  // A sweep of 3 variants x 3 seeds draws nine training curves in one figure.
  std::set<std::tuple<double, double, double>> seen;
  for (int i = 0; i < 10; ++i) {
    const Rgb c = curve_color(i);
    seen.insert({c.r, c.g, c.b});
  }
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(curve_color(10).b, curve_color(0).b);
}

}  // namespace
}  // namespace sinav::viz
