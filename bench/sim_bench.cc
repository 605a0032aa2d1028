// Simulator throughput (docs/simulator.md has the table and the command).
//
// Crowd: N humans placed uniformly at random, at least 1 m apart (centres), in a square whose area
// grows with N so the density stays 0.1 humans per m^2 (side sqrt(10 N) m: 8.9 m for 8 humans,
// 35.8 m for 128, 143 m for 2048). Goals uniform in the same square. Parameters are the paper's
// sampled ones: v_pref ~ U[0.5, 1], c ~ U[0.3, 0.7], r_prox ~ U[0, 0.8] per human (personal space
// on). The robot stands at the centre. Every world starts with the humans at their preferred
// velocity and is reset to its start state every kResetSteps steps (the reset, a copy without
// allocation, is included in the time), so the timed steps are a mix of early and late states.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sinav/base/rng.h"
#include "sinav/base/thread_pool.h"
#include "sinav/sim/sim.h"

namespace sinav {
namespace {

constexpr double kDensity = 0.1;  // humans per m^2
constexpr int kResetSteps = 50;   // 10 s of simulated time

Scene crowd(int humans, uint64_t seed) {
  Rng rng(seed);
  const double side = std::sqrt(humans / kDensity);
  Scene s;
  s.name = "bench_crowd";
  AgentParams robot;
  robot.start = robot.goal = {side / 2, side / 2};
  s.agents.push_back(robot);
  std::vector<Vec2> placed{robot.start};
  while (static_cast<int>(placed.size()) < humans + 1) {
    const Vec2 p{rng.uniform(0.0, side), rng.uniform(0.0, side)};
    bool ok = true;
    for (const Vec2& q : placed) ok = ok && abs_sq(p - q) >= 1.0;
    if (!ok) continue;
    placed.push_back(p);
    AgentParams h;
    h.start = p;
    h.goal = {rng.uniform(0.0, side), rng.uniform(0.0, side)};
    h.v_pref = rng.uniform(0.5, 1.0);
    h.cooperation = rng.uniform(0.3, 0.7);
    h.r_prox = rng.uniform(0.0, 0.8);
    s.agents.push_back(h);
  }
  s.time_limit = 1e9;
  return s;
}

World start_world(const Scene& s) {
  World w = initial_world(s);
  for (int i = 1; i < s.num_agents(); ++i) {
    w.vel[i] = preferred_velocity(s, w, i);
  }
  return w;
}

void run(benchmark::State& state, Scene scene, ThreadPool* pool) {
  const World start = start_world(scene);
  World w = start;
  SimWorkspace ws;
  RobotMotion still;
  int k = 0;
  for (auto _ : state) {
    if (++k == kResetSteps) {
      w = start;
      k = 0;
    }
    step_world(scene, w, still, ws, pool);
    benchmark::DoNotOptimize(w.pos.data());
  }
  const double humans = scene.num_humans();
  state.counters["humans"] = humans;
  state.counters["world_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["agent_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * humans,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Default: brute force below 64 agents, the grid above (SimConfig::grid_threshold), one thread.
void BM_WorldStep(benchmark::State& state) {
  run(state, crowd(static_cast<int>(state.range(0)), 1), nullptr);
}
BENCHMARK(BM_WorldStep)
    ->Arg(8)
    ->Arg(32)
    ->Arg(128)
    ->Arg(512)
    ->Arg(2048)
    ->Unit(benchmark::kMicrosecond);

// The same with a pool of 2 threads (used only at or above the grid threshold).
void BM_WorldStepThreads2(benchmark::State& state) {
  static ThreadPool pool(2);
  run(state, crowd(static_cast<int>(state.range(0)), 1), &pool);
}
BENCHMARK(BM_WorldStepThreads2)->Arg(128)->Arg(512)->Arg(2048)->Unit(benchmark::kMicrosecond);

// Neighbour search forced: brute force (threshold above N) vs grid (threshold 2).
void BM_WorldStepBruteForce(benchmark::State& state) {
  Scene s = crowd(static_cast<int>(state.range(0)), 1);
  s.config.grid_threshold = 1 << 30;
  run(state, s, nullptr);
}
BENCHMARK(BM_WorldStepBruteForce)->Arg(8)->Arg(128)->Arg(512)->Unit(benchmark::kMicrosecond);

void BM_WorldStepGrid(benchmark::State& state) {
  Scene s = crowd(static_cast<int>(state.range(0)), 1);
  s.config.grid_threshold = 2;
  run(state, s, nullptr);
}
BENCHMARK(BM_WorldStepGrid)->Arg(8)->Arg(128)->Arg(512)->Unit(benchmark::kMicrosecond);

// The same crowd with one more human standing 10 km away (west and south of it, so that it is the
// grid's lowest corner): the case where a bounding-box grid put the whole crowd into a few cells.
// World step time beside BM_WorldStep at the same N is the ratio that matters.
void BM_WorldStepFarAgent(benchmark::State& state) {
  Scene s = crowd(static_cast<int>(state.range(0)), 1);
  AgentParams far;
  far.start = far.goal = {-10000.0, -10000.0};
  s.agents.push_back(far);
  run(state, s, nullptr);
}
BENCHMARK(BM_WorldStepFarAgent)->Arg(512)->Arg(2048)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sinav

BENCHMARK_MAIN();
