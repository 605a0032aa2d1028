// The recorded-pedestrians table of `sinav reproduce` (reproduce_report.h): one model's counts as
// they are, several models' as the mean ± the 95 % half-width across their seeds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sinav/reproduce/reproduce_report.h"

namespace sinav {
namespace {

ScenarioMetrics metrics(int success, int collisions, int newcomers, int on_appearance,
                        double closest, double time_ratio) {
  ScenarioMetrics m;
  m.episodes = 100;
  m.success = success;
  m.collisions = collisions;
  m.collisions_with_newcomers = newcomers;
  m.collisions_on_appearance = on_appearance;
  m.timeouts = 100 - success - collisions;
  m.proxemic_entries = 70;
  m.closest_approach = {closest, 0.3, 100};
  m.time_ratio_robot = {time_ratio, 0.1, success};
  return m;
}

TEST(RecordedTable, OneModelAsItIsSeveralAsTheSeedsMean) {
  const std::vector<std::string> one =
      recorded_table_row("straight", "hotel", {metrics(97, 3, 2, 1, 0.75, 1.2)});
  EXPECT_EQ(one, (std::vector<std::string>{"straight", "hotel", "97", "3", "2", "1", "0", "70",
                                           "0.75", "1.20 ± 0.10"}));
  // Two seeds: collisions 2 and 4 (mean 3), timeouts 1 and 0, time ratios 1.1 and 1.3.
  const std::vector<std::string> two =
      recorded_table_row("Ours (SI) + shield", "eth",
                         {metrics(97, 2, 1, 0, 0.5, 1.1), metrics(96, 4, 3, 2, 0.7, 1.3)});
  ASSERT_EQ(two.size(), 10u);
  EXPECT_EQ(two[2].rfind("96.5 ± ", 0), 0u) << two[2];
  EXPECT_EQ(two[3].rfind("3.0 ± ", 0), 0u) << two[3];
  EXPECT_EQ(two[4].rfind("2.0 ± ", 0), 0u) << two[4];
  EXPECT_EQ(two[5].rfind("1.0 ± ", 0), 0u) << two[5];
  EXPECT_EQ(two[6].rfind("0.5 ± ", 0), 0u) << two[6];
  EXPECT_EQ(two[7], "70.0 ± 0.0");
  EXPECT_EQ(two[8].rfind("0.60 ± ", 0), 0u) << two[8];
  EXPECT_EQ(two[9].rfind("1.20 ± ", 0), 0u) << two[9];
  EXPECT_NE(two[9], "1.20 ± 0.10");  // across the seeds, not the episodes' spread
}

}  // namespace
}  // namespace sinav
