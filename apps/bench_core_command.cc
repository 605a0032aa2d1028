// `sinav bench sim` and `sinav bench env`: quick throughput figures from the CLI (the Google
// Benchmark binaries in build/bench/ give the careful numbers).
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "commands.h"
#include "sinav/base/rng.h"
#include "sinav/env/scenario.h"
#include "sinav/env/vec_env.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/sim/sim.h"

namespace sinav::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchCoreArgs {
  std::vector<int> humans{8, 32, 128, 512};
  double seconds = 0.5;  // per case
};

// Mean wall time of one world step of a circle crossing with `humans` humans (paper parameters),
// with the grid threshold forced so that `grid` decides the neighbour search.
double world_step_seconds(int humans, bool grid, double budget) {
  ScenarioSpec spec = resolve_scenario("circle_crossing_he", humans);
  spec.sim.grid_threshold = grid ? 2 : 1 << 30;
  const Scene scene = make_scene(spec, 1);
  World world = initial_world(scene);
  SimWorkspace ws;
  const RobotMotion parked{Vec2{}, world.robot_heading};
  long steps = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < budget) {
    for (int k = 0; k < 10; ++k) step_world(scene, world, parked, ws);
    steps += 10;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return elapsed / steps;
}

int run_bench_sim(const BenchCoreArgs& a) {
  if (a.seconds <= 0) throw UsageError("--seconds must be positive");
  std::printf("bench sim: circle_crossing_he, paper parameters (personal space on), robot parked\n");
  std::printf("%8s %14s %14s %14s %10s\n", "humans", "step (grid)", "per agent", "brute force",
              "grid/brute");
  for (int n : a.humans) {
    if (n < 1) throw UsageError("--humans values must be >= 1");
    const double g = world_step_seconds(n, true, a.seconds);
    const double b = world_step_seconds(n, false, a.seconds);
    std::printf("%8d %11.2f us %11.3f us %11.2f us %10.2f\n", n, g * 1e6, g * 1e6 / (n + 1),
                b * 1e6, g / b);
  }
  return 0;
}

int run_bench_env(const BenchCoreArgs& a) {
  if (a.seconds <= 0) throw UsageError("--seconds must be positive");
  std::printf("bench env: circle_crossing (7 humans), random actions, 16 envs\n");
  std::printf("%8s %8s %16s\n", "history", "threads", "env steps/s");
  for (int history : {0, 15}) {
    for (int threads : {1, 2}) {
      EnvConfig cfg;
      cfg.observation.history = history;
      VecEnv vec(cfg, 16, 1, threads);
      vec.reset();
      Rng rng(2);
      std::vector<float> actions(32);
      long steps = 0;
      const auto t0 = Clock::now();
      double elapsed = 0.0;
      while (elapsed < a.seconds) {
        for (float& x : actions) x = static_cast<float>(rng.uniform(-1.0, 1.0));
        vec.step(actions.data());
        steps += 16;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      }
      std::printf("%8d %8d %16.0f\n", history, threads, steps / elapsed);
    }
  }
  return 0;
}

}  // namespace

void add_bench_core(CLI::App* bench) {
  auto a = std::make_shared<BenchCoreArgs>();
  CLI::App* sim = bench->add_subcommand("sim", "World step time by crowd size, grid vs brute force");
  sim->add_option("--humans", a->humans, "crowd sizes")->delimiter(',')->capture_default_str();
  sim->add_option("--seconds", a->seconds, "time per case")->capture_default_str();
  register_command(sim, [a] { return run_bench_sim(*a); });
  CLI::App* env = bench->add_subcommand("env", "VecEnv steps/s, k = 0 and 15, 1 and 2 threads");
  env->add_option("--seconds", a->seconds, "time per case")->capture_default_str();
  register_command(env, [a] { return run_bench_env(*a); });
}

}  // namespace sinav::cli
