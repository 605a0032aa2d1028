// `sinav train CONFIG --out DIR`: PPO training (src/rl/trainer.h). Without libtorch the command
// exists and says so.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "sinav/config/experiment_config.h"

#ifdef SINAV_WITH_TORCH
#include "sinav/rl/trainer.h"
#endif
#include "sinav/io/config_yaml.h"

namespace sinav::cli {
namespace {

struct TrainArgs {
  std::string config;
  std::string out;
  // Kept as text: they become overrides of train.* and pass the field table's checks.
  std::string steps, seed, envs, threads;
  bool resume = false;
  bool force = false;
  bool quiet = false;
  std::vector<std::string> set;
};

ExperimentConfig load_config(const TrainArgs& a) {
  std::vector<FlagOverride> flags;
  auto flag = [&](const char* name, const std::string& value, const char* key) {
    if (!value.empty()) flags.push_back({name, std::string(key) + "=" + value});
  };
  flag("--steps", a.steps, "train.total_steps");
  flag("--seed", a.seed, "train.seed");
  flag("--envs", a.envs, "train.num_envs");
  flag("--threads", a.threads, "train.threads");
  const bool defaults = a.config == "default" || a.config == "paper";
  // Errors name the file and the key, or the --set or flag the user typed (OverrideError: exit 2).
  return load_experiment_config(defaults ? "" : a.config, a.set, flags);
}

int run_train(const TrainArgs& a) {
  if (a.resume && a.force) throw UsageError("--resume and --force exclude each other");
  ExperimentConfig config = load_config(a);
#ifndef SINAV_WITH_TORCH
  (void)config;
  std::cerr << "sinav train: this sinav was built without libtorch (SINAV_WITH_TORCH=OFF)\n";
  return 1;
#else
  rl::TrainOptions opt;
  opt.out_dir = a.out;
  opt.resume = a.resume;
  opt.force = a.force;
  opt.progress_bar = ::isatty(STDERR_FILENO);
  opt.quiet = a.quiet;
  // SIGINT (Ctrl-C) and SIGTERM (what `timeout`, Slurm and Kubernetes send) both finish the
  // update, write a checkpoint and exit 128 + the signal.
  opt.stop = install_stop_signals();
  rl::TrainOutcome r;
  try {
    r = rl::run_training(config, opt);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());  // an inconsistent config (e.g. n_steps vs num_envs)
  }
  restore_stop_signals();
  if (r.interrupted) {
    const int code = stop_exit_code();
    std::cerr << "sinav train: " << (code == 128 + SIGTERM ? "terminated" : "interrupted")
              << " at step " << r.steps << "; checkpoint written, continue with --resume\n";
    return code;
  }
  std::cerr << "sinav train: " << r.steps << " steps in " << r.wall_seconds << " s; success rate "
            << r.last.success_rate << " (last 100 episodes); model " << r.model_path << "\n";
  return 0;
#endif
}

}  // namespace

void add_train(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* sub = app.add_subcommand("train", "Train the robot policy with PPO (SPEC §7)");
  sub->add_option("CONFIG", a->config, "experiment YAML file, or `default` (the paper's Table I)")
      ->required();
  add_path_option(sub, "--out", &a->out, "run directory")->required();
  sub->add_option("--steps", a->steps, "total env steps (train.total_steps)");
  sub->add_option("--seed", a->seed, "seed (train.seed)");
  sub->add_option("--envs", a->envs, "parallel envs (train.num_envs)");
  sub->add_option("--threads", a->threads, "env stepping threads (train.threads)");
  sub->add_flag("--resume", a->resume, "continue from the newest checkpoint in DIR/checkpoints");
  sub->add_flag("--force", a->force, "overwrite a previous run in DIR");
  sub->add_flag("--quiet", a->quiet, "no progress line (only the result)");
  sub->add_option("--set", a->set, "override a config key: --set ppo.learning_rate=1e-4");
  register_command(sub, [a] { return run_train(*a); });
}

}  // namespace sinav::cli
