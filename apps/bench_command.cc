// `sinav bench ...`: throughput measurements. Each case is a subcommand of `bench`; add new ones
// (sim, env, ...) next to `train` with add_bench_case.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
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

#ifdef SINAV_WITH_TORCH
// A competing process's load: one thread that spins while `busy` is set, for as long as it lives.
class BusyCore {
 public:
  explicit BusyCore(bool wanted) {
    if (!wanted) return;
    spinner_ = std::thread([this] {
      volatile double x = 1.0;
      while (!quit_.load(std::memory_order_relaxed)) {
        if (!busy.load(std::memory_order_relaxed)) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        for (int i = 0; i < 100000; ++i) x = x * 1.0000001 + 1e-9;
      }
    });
  }
  ~BusyCore() {
    quit_ = true;
    if (spinner_.joinable()) spinner_.join();
  }
  std::atomic<bool> busy{false};

 private:
  std::atomic<bool> quit_{false};
  std::thread spinner_;
};

const char* openblas_coretype() {
  const char* v = std::getenv("OPENBLAS_CORETYPE");
  return v != nullptr ? v : "";
}

// One case: the paper's training on `threads` threads with `backend`, `loaded` with a busy core.
nlohmann::json bench_train_case(const BenchTrainArgs& a, const std::string& backend, int threads,
                                bool loaded) {
  ExperimentConfig c;
  c.train.backend = train_backend_names().parse(backend);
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
  if (!a.json) {
    std::printf("%-8s %-8d %-5s %12.0f %12.1f %12.1f %12.1f %12.1f\n", backend.c_str(), threads,
                loaded ? "yes" : "no", steps_per_s, 1e3 * sum.rollout_s / n,
                1e3 * sum.inference_s / n, 1e3 * sum.env_s / n, 1e3 * sum.update_s / n);
  }
  return {{"backend", backend},
          {"busy_core", loaded},
          {"threads", threads},
          {"steps_per_second", steps_per_s},
          {"rollout_ms", 1e3 * sum.rollout_s / n},
          {"inference_ms", 1e3 * sum.inference_s / n},
          {"env_ms", 1e3 * sum.env_s / n},
          {"update_ms", 1e3 * sum.update_s / n},
          {"steps_per_update", c.ppo.n_steps}};
}
#endif

int run_bench_train(const BenchTrainArgs& a) {
  if (a.updates < 1) throw UsageError("--updates must be >= 1");
  if (a.envs < 1) throw UsageError("--envs must be >= 1");
  for (const std::string& backend : a.backends) {
    if (!train_backend_names().contains(backend)) {
      throw UsageError("--backend values must be fused or torch, got '" + backend + "'");
    }
  }
  for (int threads : a.threads) {
    if (threads < 1) throw UsageError("--threads values must be >= 1");
  }
#ifndef SINAV_WITH_TORCH
  std::cerr << "sinav bench train: built without libtorch\n";
  return 1;
#else
  rl::configure_torch_threads(1);
  const rl::BlasInfo blas = rl::detect_blas();
  if (!a.json) {
    std::printf(
        "bench train: circle_crossing (HO/HE mix, 7 humans), history %d, %d envs, Table I "
        "PPO (2048 steps/update, 2 epochs, minibatch 64), 1 BLAS thread per thread\n%s, "
        "OPENBLAS_CORETYPE=%s\n",
        a.history, a.envs, blas.describe().c_str(),
        *openblas_coretype() != '\0' ? openblas_coretype() : "(auto)");
    std::printf("%-8s %-8s %-5s %12s %12s %12s %12s %12s\n", "backend", "threads", "busy",
                "steps/s", "rollout ms", "(infer ms)", "(env ms)", "update ms");
  }
  nlohmann::json results = nlohmann::json::array();
  BusyCore core(a.busy);
  for (const bool loaded : a.busy ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
    core.busy = loaded;
    for (const std::string& backend : a.backends) {
      for (int threads : a.threads)
        results.push_back(bench_train_case(a, backend, threads, loaded));
    }
  }
  if (a.json) {
    std::cout << nlohmann::json{{"case", "train"},
                                {"blas", blas.library},
                                {"kernels", blas.kernels},
                                {"openblas_coretype", openblas_coretype()},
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
