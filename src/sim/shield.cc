#include "sinav/sim/shield.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sinav/sim/oracle.h"
#include "sinav/sim/robot.h"

namespace sinav {
namespace {

// The actions a continuation may hold: every combination of 5 speeds and 9 turns (the
// unicycle's; for the holonomic robot the same grid is a set of velocities), the stop included.
std::vector<Vec2> action_fan() {
  std::vector<Vec2> fan;
  for (double a0 : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    for (double a1 : {-1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0}) fan.push_back({a0, a1});
  }
  return fan;
}

// The people present now, predicted at their current velocity: position and the distance the
// robot's centre must keep, per step ahead (1..steps).
struct Prediction {
  int steps = 0;
  std::vector<std::vector<Vec2>> at;      // [step - 1][person]
  std::vector<std::vector<double>> keep;  // m
};

Prediction predict(const Scene& scene, const World& world, int64_t* work) {
  Prediction p;
  p.steps = static_cast<int>(std::lround(kShieldTestHorizon / scene.config.dt));
  p.at.resize(p.steps);
  p.keep.resize(p.steps);
  // Beyond this nobody can come near within the horizon (both at 2.5 m/s).
  const double relevant = 2.0 * 2.5 * kShieldTestHorizon + 2.0;
  for (int i = 1; i < scene.num_agents(); ++i) {
    if (norm(world.pos[i] - world.pos[0]) > relevant) continue;
    Vec2 at;
    double clearance = 0.0;
    for (int k = 1; k <= p.steps; ++k) {
      if (!predict_person(scene, world, i, k, kPredictClearanceGrowth, &at, &clearance)) break;
      p.at[k - 1].push_back(at);
      p.keep[k - 1].push_back(scene.agents[0].radius + scene.agents[i].radius + clearance);
    }
  }
  *work += static_cast<int64_t>(p.steps) * scene.num_agents();
  return p;
}

// Steps the robot stays clear of the prediction holding `first` for `hold` steps and `then`
// after them.
int clear_steps(const Scene& scene, const World& world, const Prediction& p, int hold, Vec2 first,
                Vec2 then) {
  World robot;  // robot_motion_from_action reads the heading only
  robot.robot_heading = world.robot_heading;
  Vec2 pos = world.pos[0];
  for (int k = 1; k <= p.steps; ++k) {
    const RobotMotion m = robot_motion_from_action(scene, robot, k <= hold ? first : then);
    robot.robot_heading = m.heading;
    pos += m.velocity * scene.config.dt;
    for (size_t j = 0; j < p.at[k - 1].size(); ++j) {
      if (norm(pos - p.at[k - 1][j]) <= p.keep[k - 1][j]) return k - 1;
    }
  }
  return p.steps;
}

// The most steps the robot stays clear holding `first` for `hold` steps and then the best
// continuation of the fan (p.steps: clear for the whole horizon). Adds the predicted positions
// it may test to *work.
int most_clear_steps(const Scene& scene, const World& world, const Prediction& p,
                     const std::vector<Vec2>& fan, Vec2 first, int hold, int64_t* work) {
  int64_t predicted = 0;
  for (const std::vector<Vec2>& at : p.at) predicted += static_cast<int64_t>(at.size()) + 1;
  int most = 0;
  for (const Vec2& then : fan) {
    *work += predicted;
    most = std::max(most, clear_steps(scene, world, p, hold, first, then));
    if (most == p.steps) break;
  }
  return most;
}

int hold_steps(const Scene& scene, double hold_seconds) {
  return std::max(1, static_cast<int>(std::lround(hold_seconds / scene.config.dt)));
}

const std::vector<Vec2>& fan() {
  static const std::vector<Vec2> actions = action_fan();
  return actions;
}

}  // namespace

int shield_clear_steps(const Scene& scene, const World& world, Vec2 first, double hold_seconds) {
  int64_t work = 0;
  return most_clear_steps(scene, world, predict(scene, world, &work), fan(), first,
                          hold_steps(scene, hold_seconds), &work);
}

bool shield_veto(const Scene& scene, const World& world, Vec2 wanted, double policy_hold_seconds,
                 Vec2* replacement, int64_t* work) {
  int64_t unused = 0;
  if (work == nullptr) work = &unused;
  const Prediction p = predict(scene, world, work);
  if (most_clear_steps(scene, world, p, fan(), wanted, hold_steps(scene, policy_hold_seconds),
                       work) == p.steps) {
    return false;
  }
  // Vetoed: the predictive robot's next move, a way to the goal through the predicted people
  // (the fan's safe action closest to the policy's was tried first: more collisions and
  // timeouts, docs/recorded.md).
  const OraclePlan plan = plan_predictive(scene, world);
  *work += plan.work;
  *replacement = action_toward(scene, world, plan_desired_velocity(plan, scene, world));
  // The plan is holonomic: a unicycle may not be able to follow its move clear of the prediction
  // (it cannot step sideways or back). Then the fan's action that stays clear longest, if longer
  // than the plan's move, closest to that move among equals (chosen on evaluation seeds 7 and 8:
  // collisions on the five recorded scenes 18.8 / 22.2 -> 12.8 / 16.2, the circle crossing's
  // entries unchanged).
  int most = most_clear_steps(scene, world, p, fan(), *replacement, 1, work);
  if (most == p.steps) return true;
  const Vec2 planned = *replacement;
  for (const Vec2& a : fan()) {
    const int steps = most_clear_steps(scene, world, p, fan(), a, 1, work);
    if (steps > most || (steps == most && norm(a - planned) < norm(*replacement - planned))) {
      most = steps;
      *replacement = a;
    }
  }
  return true;
}

}  // namespace sinav
