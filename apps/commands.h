// The subcommands of the sinav CLI, one file each.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace sinav::cli {

// A mistake in the arguments (exit code 2), as opposed to a runtime failure (exit code 1).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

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

}  // namespace sinav::cli
