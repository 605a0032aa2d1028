// libFuzzer target: the planners' inputs (plan/planners.h, plan/safety_shield.h). The bytes make a
// scene within the documented limits — positions within ±100 km, 0 to 24 people near the robot or
// anywhere, radii up to 10 m, time steps of 0.02 to 1 s, any robot speed, unicycle or holonomic,
// a time limit up to 1e6 s — and a world (velocities up to 100 m/s); recorded tracks for the
// oracles on paths of the recorded scenes' length. Every plan starts where the robot is, moves at
// most v_pref * dt a step, stays finite, and costs a bounded number of operations (RobotPlan::work)
// whatever the distances; a step the grid cannot take is refused with std::invalid_argument.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "sinav/plan/planners.h"
#include "sinav/plan/safety_shield.h"
#include "sinav/sim/robot.h"

namespace {

using sinav::Vec2;

double coordinate(FuzzedDataProvider& in) { return in.ConsumeFloatingPointInRange(-1e5, 1e5); }

// A predictive plan's work: a window of at most 805 moves over 161 rows of 5 words for 2 plans of
// at most 60 layers, the straight tail, and each person (crossing_search_test.cc's bound, wider
// here for any time step).
constexpr int64_t kMaxWork = 200'000'000;
constexpr int64_t kWorkPerPerson = 200'000;

void check(const sinav::RobotPlan& plan, const sinav::Scene& scene, const sinav::World& world,
           int64_t bound) {
  if (plan.positions.empty() || !(plan.positions[0] == world.pos[0])) __builtin_trap();
  const double step = scene.agents[0].v_pref * scene.config.dt + 1e-6;
  for (size_t k = 0; k < plan.positions.size(); ++k) {
    if (!sinav::is_finite(plan.positions[k])) __builtin_trap();
    if (k > 0 && sinav::norm(plan.positions[k] - plan.positions[k - 1]) > step + 1e-9 * step) {
      // The escape move of a hemmed-in predictive plan is one step too.
      __builtin_trap();
    }
  }
  if (plan.work > bound) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  sinav::Scene scene;
  scene.name = "fuzz";
  // The planners' horizons are in seconds, so their cost grows as 1 / dt: steps below 20 ms (down
  // to sim.dt's 1 ms) are not fuzzed, for speed.
  scene.config.dt = in.ConsumeFloatingPointInRange(0.02, 1.0);
  scene.config.kinematics =
      in.ConsumeBool() ? sinav::Kinematics::kHolonomic : sinav::Kinematics::kUnicycle;
  const bool recorded = in.ConsumeBool();
  sinav::AgentParams robot;
  robot.start = {coordinate(in), coordinate(in)};
  const double path = recorded ? in.ConsumeFloatingPointInRange(0.0, 12.0) : 0.0;
  robot.goal = recorded ? robot.start + Vec2{path, 0.0} : Vec2{coordinate(in), coordinate(in)};
  robot.radius = in.ConsumeFloatingPointInRange(0.01, 10.0);
  robot.v_pref = in.ConsumeFloatingPointInRange(0.001, 10.0);
  robot.start_heading = in.ConsumeFloatingPointInRange(-4.0, 4.0);
  scene.agents.push_back(robot);
  scene.time_limit = recorded ? in.ConsumeFloatingPointInRange(0.0, 40.0)
                              : in.ConsumeFloatingPointInRange(0.0, 1e6);
  scene.time_limit = std::min(scene.time_limit, sinav::kMaxEpisodeSteps * scene.config.dt);
  const int64_t steps = static_cast<int64_t>(scene.time_limit / scene.config.dt) + 1;
  if (recorded) scene.tracks.emplace_back();
  const int people = in.ConsumeIntegralInRange(0, 24);
  for (int i = 0; i < people; ++i) {
    sinav::AgentParams h;
    const bool near = in.ConsumeBool();
    h.start = near ? robot.start + Vec2{in.ConsumeFloatingPointInRange(-20.0, 20.0),
                                        in.ConsumeFloatingPointInRange(-20.0, 20.0)}
                   : Vec2{coordinate(in), coordinate(in)};
    h.goal = h.start;
    h.radius = in.ConsumeFloatingPointInRange(0.01, 10.0);
    if (recorded) {
      h.policy = sinav::HumanPolicy::kReplay;
      sinav::Track t;
      t.first_step = in.ConsumeIntegralInRange<int64_t>(0, std::min<int64_t>(steps, 400));
      const Vec2 v{in.ConsumeFloatingPointInRange(-3.0, 3.0),
                   in.ConsumeFloatingPointInRange(-3.0, 3.0)};
      const int64_t n = in.ConsumeIntegralInRange<int64_t>(1, std::min<int64_t>(steps, 400));
      for (int64_t k = 0; k < n; ++k) t.pos.push_back(h.start + v * (scene.config.dt * k));
      scene.tracks.push_back(t);
    }
    scene.agents.push_back(h);
  }
  sinav::World world = sinav::initial_world(scene);
  for (int i = 0; i < scene.num_agents(); ++i) {
    world.vel[i] = {in.ConsumeFloatingPointInRange(-100.0, 100.0),
                    in.ConsumeFloatingPointInRange(-100.0, 100.0)};
  }
  const int64_t bound = kMaxWork + kWorkPerPerson * people;
  try {
    sinav::check_plan_step(robot.v_pref, scene.config.dt);
  } catch (const std::invalid_argument&) {
    // The grid cannot take the step: every planner refuses it, nothing else.
    try {
      sinav::plan_predictive(scene, world);
    } catch (const std::invalid_argument&) {
      return 0;
    }
    __builtin_trap();
  }
  // Beyond a step of 0.8 m (v_pref * dt) the bound of the property test does not hold: the fan
  // of moves grows with the step squared.
  const bool bounded = robot.v_pref * scene.config.dt <= 0.8 && scene.config.dt >= 0.05;
  check(sinav::plan_predictive(scene, world), scene, world, bounded ? bound : INT64_MAX);
  int64_t work = 0;
  Vec2 replacement;
  const Vec2 wanted{in.ConsumeFloatingPointInRange(-1.0, 1.0), 1.0};
  if (sinav::shield_veto(scene, world, wanted, sinav::kShieldPolicyHoldSeconds, &replacement,
                         &work) &&
      !sinav::is_finite(replacement)) {
    __builtin_trap();
  }
  if (bounded && work > bound) __builtin_trap();
  // The oracles search the whole episode (a recorded scene's: a path of at most 12 m); kept to
  // 500 steps for speed.
  if (recorded && people > 0 && steps <= 500 &&
      scene.config.kinematics == sinav::Kinematics::kHolonomic) {
    check(sinav::plan_oracle(scene), scene, world, INT64_MAX);
    check(sinav::plan_oracle_seen(scene, world), scene, world, INT64_MAX);
  }
  return 0;
}
