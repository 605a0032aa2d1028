// progress.csv reading and the convergence criterion of train.converge_* and sinav sweep.
#include "sinav/io/progress_csv.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sinav {
namespace {

TEST(ProgressCsv, ReadsTheColumnsByNameAndSkipsATornLastLine) {
  const std::string path = ::testing::TempDir() + "/progress_test.csv";
  std::ofstream(path) << "step,episodes,success_rate,collision_rate\n"
                         "2048,10,0.1000,0.2\n4096,22,0.5000,0.1\n6144,3";
  const ProgressColumns p = read_progress_csv(path);
  EXPECT_EQ(p.step, (std::vector<double>{2048, 4096}));
  EXPECT_EQ(p.success_rate, (std::vector<double>{0.1, 0.5}));
  EXPECT_TRUE(read_progress_csv(path + ".missing").step.empty());
  std::ofstream(path) << "step,success_rate\n2048,abc\n";
  EXPECT_THROW(read_progress_csv(path), std::invalid_argument);
  std::remove(path.c_str());
}

TEST(ProgressCsv, ConvergedAtTheLastUpdateOfTheFirstLongEnoughStreak) {
  ProgressColumns p;
  p.step = {1, 2, 3, 4, 5, 6, 7};
  p.success_rate = {0.96, 0.97, 0.5, 0.95, 0.99, 0.96, 1.0};
  EXPECT_EQ(converged_step(p, 0.95, 2), 2);
  EXPECT_EQ(converged_step(p, 0.95, 3), 6);  // the streak 4..6; the dip at 3 restarts it
  EXPECT_EQ(converged_step(p, 0.95, 5), -1);
  EXPECT_EQ(converged_step(p, 0.999, 1), 7);
}

}  // namespace
}  // namespace sinav
