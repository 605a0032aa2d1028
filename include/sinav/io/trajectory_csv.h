// Trajectory files: one row per (step, episode, agent) with columns
// step,episode,agent,x,y,vx,vy,r_prox (SI units). Agent 0 is the robot.
#pragma once

#include <fstream>
#include <string>

#include "sinav/world.h"

namespace sinav {

class TrajectoryWriter {
 public:
  // Throws std::runtime_error naming the path if it cannot be opened.
  explicit TrajectoryWriter(const std::string& path);
  void write(const Scene& scene, const World& world, int episode);
  void close();  // flushes; throws if the disk write failed

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace sinav
