// The planning robots (include/sinav/plan/planners.h, docs/recorded.md): one oracle plan (a whole
// episode's space-time search), one predictive plan (from the start, people at constant
// velocity) and one seen-oracle episode (all its plans) per recorded scene, episode seeds 0..7 in
// turn, holonomic robot. The reference in the same run: one step of the world the plan is made
// in, the `orca` robot's velocity included.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "sinav/env/episode.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/plan/baseline_driver.h"
#include "sinav/plan/planners.h"
#include "sinav/sim/robot.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

const char* const kScenes[] = {"eth", "hotel", "univ", "zara1", "zara2"};
constexpr int kSeeds = 8;

std::vector<Scene> scenes_of(int scene) {
  ScenarioSpec spec = named_scenario(kScenes[scene]);
  spec.sim.kinematics = Kinematics::kHolonomic;
  std::vector<Scene> out;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) out.push_back(make_scene(spec, seed));
  return out;
}

void BM_RobotPlan(benchmark::State& state) {
  const std::vector<Scene> scenes = scenes_of(static_cast<int>(state.range(0)));
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan_oracle(scenes[k++ % scenes.size()]));
  }
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_RobotPlan)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

void BM_PredictivePlan(benchmark::State& state) {
  const std::vector<Scene> scenes = scenes_of(static_cast<int>(state.range(0)));
  std::vector<World> worlds;
  for (const Scene& s : scenes) worlds.push_back(initial_world(s));
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % scenes.size();
    benchmark::DoNotOptimize(plan_predictive(scenes[i], worlds[i]));
  }
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_PredictivePlan)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

// A whole episode of the seen-oracle: a plan at the start and again whenever someone appears.
void BM_SeenOracleEpisode(benchmark::State& state) {
  const std::vector<Scene> scenes = scenes_of(static_cast<int>(state.range(0)));
  SimWorkspace ws;
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        run_baseline_episode(scenes[k++ % scenes.size()], BaselinePolicy::kOracleSeen, ws));
  }
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_SeenOracleEpisode)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

// The reference: a world step of the same scenes with the `orca` robot's velocity computed.
void BM_WorldStepWithOrcaRobot(benchmark::State& state) {
  const std::vector<Scene> scenes = scenes_of(static_cast<int>(state.range(0)));
  SimWorkspace ws;
  ws.per_thread.resize(1);
  AgentScratch robot_scratch;
  size_t k = 0;
  for (auto _ : state) {
    const Scene& s = scenes[k++ % scenes.size()];
    World w = initial_world(s);
    const Vec2 v = baseline_desired_velocity(BaselinePolicy::kOrca, s, w, robot_scratch);
    step_world(s, w, robot_motion_from_action(s, w, action_toward(s, w, v)), ws);
    benchmark::DoNotOptimize(w.pos.data());
  }
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(BM_WorldStepWithOrcaRobot)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sinav

BENCHMARK_MAIN();
