// Trajectory files: one row per (step, episode, agent) with columns
// step,episode,agent,x,y,vx,vy,r_prox (SI units). Agent 0 is the robot.
#pragma once

#include <fstream>
#include <string>

#include "sinav/base/files.h"
#include "sinav/sim/world.h"

namespace sinav {

// Written beside the target and renamed onto it by close(): a run that fails (a full disk) or is
// stopped before close() leaves an earlier file of that name intact and no partial one.
class TrajectoryWriter {
 public:
  // Throws std::runtime_error naming the path if it cannot be opened.
  explicit TrajectoryWriter(const std::string& path);
  void write(const Scene& scene, const World& world, int episode);
  void close();  // flushes and renames onto the path; throws if the disk write failed

 private:
  AtomicFile file_;
  std::ofstream out_;
};

}  // namespace sinav
