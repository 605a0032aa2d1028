#include "sinav/io/trajectory_csv.h"

#include <cstdio>
#include <stdexcept>

namespace sinav {

TrajectoryWriter::TrajectoryWriter(const std::string& path)
    : file_(path), out_(file_.temp_path()) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  out_ << "step,episode,agent,x,y,vx,vy,r_prox\n";
}

void TrajectoryWriter::write(const Scene& scene, const World& world, int episode) {
  char line[256];
  for (int i = 0; i < world.num_agents(); ++i) {
    std::snprintf(line, sizeof(line), "%lld,%d,%d,%.6f,%.6f,%.6f,%.6f,%.4f\n",
                  static_cast<long long>(world.step), episode, i, world.pos[i].x, world.pos[i].y,
                  world.vel[i].x, world.vel[i].y, scene.agents[i].r_prox);
    out_ << line;
  }
}

void TrajectoryWriter::close() {
  out_.close();
  if (out_.fail()) throw std::runtime_error(file_.path() + ": write failed");
  file_.commit();
}

}  // namespace sinav
