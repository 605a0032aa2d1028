// The subcommands of the sinav CLI, one file each.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace sinav::cli {

// A mistake in the arguments (exit code 2), as opposed to a runtime failure (exit code 1).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Episode counts of eval, simulate, render and calibrate: 1 to this (each evaluated episode keeps
// its metrics in memory, ~100 bytes).
constexpr int kMaxEpisodes = 1'000'000;

// A `--seed`-like option: a decimal integer 0 to 2^64 - 1; "-1" and 2^64 are usage errors (CLI11
// alone would wrap or saturate them).
CLI::Option* add_seed_option(CLI::App* sub, const std::string& name, uint64_t* seed,
                             const std::string& help);
// An episode-count option checked against [1, kMaxEpisodes] (min_episodes 0 where 0 means "the
// default").
CLI::Option* add_episodes_option(CLI::App* sub, int* episodes, const std::string& help,
                                 int min_episodes = 1);

// A path option (--out, --trajectories): an empty value is a usage error naming the option.
CLI::Option* add_path_option(CLI::App* sub, const std::string& name, std::string* path,
                             const std::string& help);

// SIGINT and SIGTERM set the returned flag (a training loop checks it after each update and
// writes a checkpoint); a second signal kills at once. stop_exit_code() is 128 + the signal.
std::atomic<bool>* install_stop_signals();
void restore_stop_signals();
int stop_exit_code();

// Registers a subcommand and the function that runs it once parsed.
void register_command(CLI::App* sub, std::function<int()> run);
int run_selected(const CLI::App& app);

void add_simulate(CLI::App& app);
void add_train(CLI::App& app);
void add_bench(CLI::App& app);
void add_bench_core(CLI::App* bench);  // bench sim, bench env
void add_config(CLI::App& app);
void add_eval(CLI::App& app);
void add_render(CLI::App& app);
void add_reproduce(CLI::App& app);
void add_calibrate(CLI::App& app);
void add_sweep(CLI::App& app);

}  // namespace sinav::cli
