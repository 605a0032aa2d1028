// `sinav reproduce`: the main job (src/reproduce/). Parses the arguments and runs the pipeline.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "commands.h"
#include "status_line.h"

#ifdef SINAV_WITH_TORCH
#include "sinav/base/files.h"
#include "sinav/reproduce/reproduce.h"
#endif

namespace sinav::cli {
namespace {

// Seeds per method: 1 to this (each seed is three 2 M-step trainings).
constexpr int kMaxReproduceSeeds = 1000;

struct ReproduceArgs {
  std::string budget = "quick";
  int seeds = 0;  // 0: the budget's (quick 1, paper 3)
  std::string out = "runs/reproduce";
  int episodes = 100;
  uint64_t eval_seed = 1000;
  std::string configs = SINAV_CONFIG_DIR;
  long long steps = -1;  // overrides the budget
  int envs = -1;
  int jobs = 0;  // trainings at once; 0: one per hardware thread
  bool quiet = false;
};

int run_reproduce(const ReproduceArgs& args, const std::string& command_line) {
#ifndef SINAV_WITH_TORCH
  (void)args;
  (void)command_line;
  throw std::runtime_error("sinav reproduce needs training; this sinav was built without libtorch");
#else
  ReproduceOptions options;
  try {
    options = reproduce_budget(args.budget);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.steps > 0) {
    options.budget = "custom (--steps)";
    options.steps_per_run = args.steps;
  }
  if (args.seeds > 0) options.seeds = args.seeds;
  options.out_dir = args.out;
  options.config_dir = args.configs;
  options.episodes = args.episodes;
  options.eval_seed = args.eval_seed;
  options.envs = args.envs;
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.jobs = args.jobs > 0 ? args.jobs : hardware;
  options.command = command_line;
  // SIGINT / SIGTERM: the trainings checkpoint; the next `sinav reproduce` resumes them.
  options.stop = install_stop_signals();
  StatusLine status(args.quiet, 30.0, 1.0);
  std::mutex status_mutex;
  options.progress = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(status_mutex);
    status.show(line);
  };
  options.progress_seconds = ::isatty(STDERR_FILENO) ? 1.0 : 30.0;
  const RunDirLock lock(args.out);  // one reproduction per output directory
  const ReproduceOutputs out = run_reproduction(options, std::cerr);
  restore_stop_signals();
  status.finish();
  if (out.stopped) {
    std::cerr << "reproduce: stopped; every training wrote a checkpoint, and the same command "
                 "continues them\n";
    return stop_exit_code();
  }
  std::cout << "reproduce: wrote " << out.report_md << ", " << out.report_html << " and "
            << out.replay_html << "\n";
  return 0;
#endif
}

}  // namespace

void add_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Train SI, SA k=0 and SA k=15, evaluate them and write the paper's Table II");
  sub->add_option("--budget", args->budget,
                  "quick (2 M steps per run, 1 seed: about 4 minutes on 2 cores) or paper (2 M "
                  "steps, 3 seeds)")
      ->capture_default_str();
  sub->add_option("--seeds", args->seeds, "training seeds per method (default: the budget's)")
      ->check(CLI::Range(1, kMaxReproduceSeeds));
  add_path_option(sub, "--out", &args->out, "output directory")->capture_default_str();
  add_episodes_option(sub, &args->episodes, "evaluation episodes per scenario")
      ->capture_default_str();
  add_seed_option(sub, "--eval-seed", &args->eval_seed, "seed of the evaluation episodes");
  sub->add_option("--configs", args->configs, "directory holding the experiment configs")
      ->capture_default_str();
  sub->add_option("--steps", args->steps, "env steps per run (overrides --budget)")
      ->check(CLI::Range(1LL, 1LL << 50));
  sub->add_option("--envs", args->envs, "parallel envs per run (overrides the configs)")
      ->check(CLI::Range(1, 4096));
  sub->add_option("--jobs", args->jobs,
                  "trainings at once, one thread each (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("--quiet", args->quiet, "no progress line");
  register_command(sub, [args] {
    std::string cmd = "sinav reproduce --budget " + args->budget + " --out " + args->out +
                      " --episodes " + std::to_string(args->episodes);
    if (args->seeds > 0) cmd += " --seeds " + std::to_string(args->seeds);
    if (args->steps > 0) cmd += " --steps " + std::to_string(args->steps);
    if (args->envs > 0) cmd += " --envs " + std::to_string(args->envs);
    return run_reproduce(*args, cmd);
  });
}

}  // namespace sinav::cli
