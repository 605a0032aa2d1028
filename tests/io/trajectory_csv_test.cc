// Trajectory files (src/io/trajectory_csv.cc): a header, then one row per agent and step with
// the state in SI units; an unwritable path is an error naming it.
#include "sinav/io/trajectory_csv.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.h"

namespace sinav {
namespace {

TEST(TrajectoryCsv, OneRowPerAgentAndStep) {
  const Scene s = test::scene_of({test::agent({0, 0}, {5, 0}),
                                  test::agent({3, 1}, {-3, 1}, 1.0, 0.5, 0.4)});
  World w = initial_world(s);
  const std::string path = ::testing::TempDir() + "/sinav_trajectory.csv";
  TrajectoryWriter out(path);
  out.write(s, w, 0);
  w.step = 1;
  w.pos[1] = {2.5, 1.0};
  w.vel[1] = {-0.5, 0.0};
  out.write(s, w, 0);
  out.close();
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "step,episode,agent,x,y,vx,vy,r_prox");
  EXPECT_EQ(lines[4], "1,0,1,2.500000,1.000000,-0.500000,0.000000,0.4000");
  EXPECT_THROW(TrajectoryWriter("/nonexistent_sinav_dir/t.csv"), std::runtime_error);
}

}  // namespace
}  // namespace sinav
