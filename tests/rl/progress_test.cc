// Training progress (src/rl/progress.cc): the episode window's rates, progress.csv written by
// this side and read by the reports' reader (io/progress_csv.h), truncation on resume, and the
// terminal line.
#include "sinav/rl/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sinav/io/progress_csv.h"

namespace sinav::rl {
namespace {

TEST(EpisodeWindow, RatesOverTheLastEpisodesOnly) {
  EpisodeWindow window(4);
  ProgressRow row;
  window.fill(&row);
  EXPECT_EQ(row.success_rate, 0.0);  // empty
  for (int i = 0; i < 3; ++i) window.add({EpisodeEnd::kCollision, -1.0f, 10});
  for (int i = 0; i < 4; ++i) window.add({EpisodeEnd::kSuccess, 2.0f, 20});
  window.fill(&row);
  EXPECT_EQ(window.episodes().size(), 4u);
  EXPECT_DOUBLE_EQ(row.success_rate, 1.0);  // the collisions have left the window
  EXPECT_DOUBLE_EQ(row.collision_rate, 0.0);
  EXPECT_DOUBLE_EQ(row.ep_return_mean, 2.0);
  EXPECT_DOUBLE_EQ(row.ep_length_mean, 20.0);
  window.add({EpisodeEnd::kTimeout, 0.0f, 30});
  window.fill(&row);
  EXPECT_DOUBLE_EQ(row.timeout_rate, 0.25);
}

TEST(ProgressCsvFile, WrittenRowsReadBackAndTruncateOnResume) {
  const std::string path = ::testing::TempDir() + "/sinav_progress.csv";
  std::remove(path.c_str());
  truncate_progress_csv(path, 0);  // a new run: the header alone
  for (int k = 1; k <= 3; ++k) {
    ProgressRow row;
    row.step = 2048 * k;
    row.success_rate = 0.25 * k;
    append_line(path, format_progress_row(row));
  }
  ProgressColumns c = read_progress_csv(path);
  EXPECT_EQ(c.step, (std::vector<double>{2048, 4096, 6144}));
  EXPECT_EQ(c.success_rate, (std::vector<double>{0.25, 0.5, 0.75}));
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, kProgressColumns);
  in.close();
  truncate_progress_csv(path, 4096);  // resumed from the checkpoint at 4096 steps
  c = read_progress_csv(path);
  EXPECT_EQ(c.step, (std::vector<double>{2048, 4096}));
}

TEST(ProgressBar, ShowsTheShareAndTheRate) {
  ProgressRow row;
  row.step = 800'000;
  row.success_rate = 0.93;
  const std::string line = progress_bar_line(row, 2'000'000, 100.0, 0);
  EXPECT_NE(line.find("40.0%"), std::string::npos) << line;
  EXPECT_NE(line.find("success 0.93"), std::string::npos) << line;
}

}  // namespace
}  // namespace sinav::rl
