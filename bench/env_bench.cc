// Env throughput with random actions (8 agents: robot + 7 humans, circle crossing), k = 0 and
// k = 15, single env and vector env with 1 and 2 threads. Counter "env_steps/s" is the figure to
// read; the README table comes from: build/bench/sinav_bench_env --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <vector>

#include "sinav/base/rng.h"
#include "sinav/env/env.h"
#include "sinav/env/vec_env.h"
#include "sinav/io/scenario_catalogue.h"

namespace sinav {
namespace {

EnvConfig circle(int history) {
  EnvConfig cfg;
  cfg.scenario = named_scenario("circle_crossing");
  cfg.observation.history = history;
  cfg.observation.max_humans = 7;
  return cfg;
}

void BM_EnvStep(benchmark::State& state) {
  Env env(circle(static_cast<int>(state.range(0))));
  std::vector<float> obs(env.obs_size()), mask(7);
  Rng rng(1);
  uint64_t episode = 0;
  env.reset(episode++, obs.data(), mask.data());
  float a[2];
  for (auto _ : state) {
    a[0] = static_cast<float>(rng.uniform(-1.0, 1.0));
    a[1] = static_cast<float>(rng.uniform(-1.0, 1.0));
    if (env.step(a, obs.data(), mask.data()).terminated) {
      env.reset(episode++, obs.data(), mask.data());
    }
    benchmark::DoNotOptimize(obs.data());
  }
  state.counters["env_steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvStep)->ArgName("k")->Arg(0)->Arg(15)->UseRealTime();

// args: history k, threads; 16 envs.
void BM_VecEnvStep(benchmark::State& state) {
  const int envs = 16;
  VecEnv vec(circle(static_cast<int>(state.range(0))), envs, 1, static_cast<int>(state.range(1)));
  vec.reset();
  Rng rng(2);
  std::vector<float> actions(2 * envs);
  for (auto _ : state) {
    for (float& x : actions) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    vec.step(actions.data());
    benchmark::DoNotOptimize(vec.observations());
  }
  state.counters["env_steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * envs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VecEnvStep)
    ->ArgNames({"k", "threads"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({15, 1})
    ->Args({15, 2})
    ->UseRealTime();

}  // namespace
}  // namespace sinav

BENCHMARK_MAIN();
