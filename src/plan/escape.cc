#include "sinav/plan/escape.h"

#include <algorithm>
#include <cmath>

#include "sinav/plan/prediction.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

std::vector<Vec2> make_fan() {
  std::vector<Vec2> fan;
  for (double a0 : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    for (double a1 : {-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0}) fan.push_back({a0, a1});
  }
  return fan;
}

// Steps the robot stays clear of the foresight holding `first` for `hold` steps and `then` after
// them.
int clear_steps(const Scene& scene, const World& world, const Foresight& f, int hold, Vec2 first,
                Vec2 then) {
  World robot;  // robot_motion_from_action reads the heading only
  robot.robot_heading = world.robot_heading;
  Vec2 pos = world.pos[0];
  for (int k = 1; k <= f.steps; ++k) {
    const RobotMotion m = robot_motion_from_action(scene, robot, k <= hold ? first : then);
    robot.robot_heading = m.heading;
    pos += m.velocity * scene.config.dt;
    for (size_t j = 0; j < f.at[k - 1].size(); ++j) {
      if (norm(pos - f.at[k - 1][j]) <= f.keep[k - 1][j]) return k - 1;
    }
  }
  return f.steps;
}

}  // namespace

Foresight foresee(const Scene& scene, const World& world, double horizon_seconds, int64_t* work) {
  Foresight f;
  f.steps = static_cast<int>(std::lround(horizon_seconds / scene.config.dt));
  f.at.resize(f.steps);
  f.keep.resize(f.steps);
  // Beyond this nobody can come near within the horizon (both at 2.5 m/s).
  const double relevant = 2.0 * 2.5 * horizon_seconds + 2.0;
  for (int i = 1; i < scene.num_agents(); ++i) {
    if (norm(world.pos[i] - world.pos[0]) > relevant) continue;
    Vec2 at;
    double clearance = 0.0;
    for (int k = 1; k <= f.steps; ++k) {
      if (!predict_person(scene, world, i, k, kPredictClearanceGrowth, &at, &clearance)) break;
      f.at[k - 1].push_back(at);
      f.keep[k - 1].push_back(scene.agents[0].radius + scene.agents[i].radius + clearance);
    }
  }
  *work += static_cast<int64_t>(f.steps) * scene.num_agents();
  return f;
}

const std::vector<Vec2>& escape_fan() {
  static const std::vector<Vec2> fan = make_fan();
  return fan;
}

int most_clear_steps(const Scene& scene, const World& world, const Foresight& f, Vec2 first,
                     int hold, int64_t* work) {
  int64_t foreseen = 0;
  for (const std::vector<Vec2>& at : f.at) foreseen += static_cast<int64_t>(at.size()) + 1;
  int most = 0;
  for (const Vec2& then : escape_fan()) {
    *work += foreseen;
    const int steps = clear_steps(scene, world, f, hold, first, then);
    most = std::max(most, steps);
    // Clear throughout, or hit while still holding `first`: no other continuation changes that.
    if (most == f.steps || steps < hold) break;
  }
  return most;
}

Vec2 escape_action(const Scene& scene, const World& world, const Foresight& f, Vec2 preferred,
                   int64_t* work) {
  int most = most_clear_steps(scene, world, f, preferred, 1, work);
  Vec2 best = preferred;
  if (most == f.steps) return best;
  for (const Vec2& a : escape_fan()) {
    const int steps = most_clear_steps(scene, world, f, a, 1, work);
    if (steps > most || (steps == most && norm(a - preferred) < norm(best - preferred))) {
      most = steps;
      best = a;
    }
  }
  return best;
}

}  // namespace sinav
