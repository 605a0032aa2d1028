// `sinav bench ...`: throughput measurements. Each case is a subcommand of `bench`; add new ones
// (sim, env, ...) next to `train` with add_bench_case.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "sinav/config/experiment_config.h"

#ifdef SINAV_WITH_TORCH
#include "sinav/rl/torch_setup.h"
#include "sinav/rl/trainer.h"
#endif

namespace sinav::cli {
namespace {

struct BenchTrainArgs {
  int updates = 6;  // measured iterations per thread count (after one warm-up)
  int envs = 16;
  std::vector<int> threads{1, 2};
  std::vector<std::string> backends{"fused", "torch"};
  bool busy = false;  // also measure with a competing busy thread on one core
  int history = 15;
  bool json = false;
};

int run_bench_train(const BenchTrainArgs& a) {
  if (a.updates < 1) throw UsageError("--updates must be >= 1");
  if (a.envs < 1) throw UsageError("--envs must be >= 1");
#ifndef SINAV_WITH_TORCH
  std::cerr << "sinav bench train: built without libtorch\n";
  return 1;
#else
  rl::configure_torch_threads(1);
  const rl::BlasInfo blas = rl::detect_blas();
  nlohmann::json results = nlohmann::json::array();
  if (!a.json) {
    std::printf(
        "bench train: circle_crossing (HO/HE mix, 7 humans), history %d, %d envs, Table I "
        "PPO (2048 steps/update, 2 epochs, minibatch 64), 1 BLAS thread per thread\n%s, "
        "OPENBLAS_CORETYPE=%s\n",
        a.history, a.envs, blas.describe().c_str(),
        std::getenv("OPENBLAS_CORETYPE") ? std::getenv("OPENBLAS_CORETYPE") : "(auto)");
    std::printf("%-8s %-8s %-5s %12s %12s %12s %12s %12s\n", "backend", "threads", "busy",
                "steps/s", "rollout ms", "(infer ms)", "(env ms)", "update ms");
  }
  // A competing process's load: one thread that spins for as long as it is asked to.
  std::atomic<bool> spin{false}, quit{false};
  std::thread spinner;
  if (a.busy) {
    spinner = std::thread([&] {
      volatile double x = 1.0;
      while (!quit.load(std::memory_order_relaxed)) {
        if (!spin.load(std::memory_order_relaxed)) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        for (int i = 0; i < 100000; ++i) x = x * 1.0000001 + 1e-9;
      }
    });
  }
  for (const bool loaded : a.busy ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
  spin = loaded;
  for (const std::string& backend : a.backends) {
  if (backend != "fused" && backend != "torch") {
    throw UsageError("--backend values must be fused or torch, got '" + backend + "'");
  }
  for (int threads : a.threads) {
    if (threads < 1) throw UsageError("--threads values must be >= 1");
    ExperimentConfig c;
    c.train.backend = backend == "fused" ? TrainBackend::kFused : TrainBackend::kTorch;
    c.train.num_envs = a.envs;
    c.train.threads = threads;
    c.env.observation.history = a.history;
    if (c.ppo.n_steps % a.envs != 0) c.ppo.n_steps = (c.ppo.n_steps / a.envs) * a.envs;
    rl::Trainer trainer(c);
    trainer.iterate();  // warm-up
    rl::IterationTiming sum;
    for (int i = 0; i < a.updates; ++i) {
      trainer.iterate();
      const rl::IterationTiming& t = trainer.last_timing();
      sum.inference_s += t.inference_s;
      sum.env_s += t.env_s;
      sum.rollout_s += t.rollout_s;
      sum.update_s += t.update_s;
    }
    const double n = a.updates;
    const double steps_per_s = c.ppo.n_steps * n / (sum.rollout_s + sum.update_s);
    results.push_back({{"backend", backend},
                       {"busy_core", loaded},
                       {"threads", threads},
                       {"steps_per_second", steps_per_s},
                       {"rollout_ms", 1e3 * sum.rollout_s / n},
                       {"inference_ms", 1e3 * sum.inference_s / n},
                       {"env_ms", 1e3 * sum.env_s / n},
                       {"update_ms", 1e3 * sum.update_s / n},
                       {"steps_per_update", c.ppo.n_steps}});
    if (!a.json) {
      std::printf("%-8s %-8d %-5s %12.0f %12.1f %12.1f %12.1f %12.1f\n", backend.c_str(),
                  threads, loaded ? "yes" : "no", steps_per_s, 1e3 * sum.rollout_s / n,
                  1e3 * sum.inference_s / n, 1e3 * sum.env_s / n, 1e3 * sum.update_s / n);
    }
  }
  }
  }
  quit = true;
  if (spinner.joinable()) spinner.join();
  if (a.json) {
    std::cout << nlohmann::json{{"case", "train"},
                                {"blas", blas.library},
                                {"kernels", blas.kernels},
                                {"openblas_coretype", std::getenv("OPENBLAS_CORETYPE")
                                                          ? std::getenv("OPENBLAS_CORETYPE")
                                                          : ""},
                                {"results", results}}
                     .dump(2)
              << "\n";
  }
  return 0;
#endif
}

}  // namespace

void add_bench(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Throughput of the simulator, env and training");
  bench->require_subcommand(1);

  auto a = std::make_shared<BenchTrainArgs>();
  CLI::App* train = bench->add_subcommand(
      "train", "Whole-loop PPO env steps/s on circle crossing (paper config), rollout vs update");
  train->add_option("--updates", a->updates, "measured updates per thread count")
      ->capture_default_str();
  train->add_option("--envs", a->envs, "parallel envs")->capture_default_str();
  train->add_option("--threads", a->threads, "env thread counts to measure")
      ->delimiter(',')
      ->capture_default_str();
  train->add_option("--backend", a->backends, "back ends to measure (fused, torch)")
      ->delimiter(',')
      ->capture_default_str();
  train->add_option("--history", a->history, "observation history k")->capture_default_str();
  train->add_flag("--busy", a->busy,
                  "measure again with a competing thread spinning on one core (a busy machine)");
  train->add_flag("--json", a->json, "print JSON");
  register_command(train, [a] { return run_bench_train(*a); });

  add_bench_core(bench);
  register_command(bench, [bench] { return run_selected(*bench); });
}

}  // namespace sinav::cli
