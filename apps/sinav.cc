// The sinav command line: thin, parses arguments and calls the library.
// Exit codes: 0 ok, 1 runtime error (including bad file contents), 2 usage error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"sinav: socially integrated crowd navigation (simulator, training, evaluation)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");
  sinav::cli::add_simulate(app);
  sinav::cli::add_train(app);
  sinav::cli::add_bench(app);
  sinav::cli::add_config(app);
  sinav::cli::add_eval(app);
  sinav::cli::add_render(app);
  sinav::cli::add_reproduce(app);
  sinav::cli::add_calibrate(app);
  sinav::cli::add_sweep(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return sinav::cli::run_selected(app);
  } catch (const sinav::cli::UsageError& e) {
    std::cerr << "sinav: usage error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sinav: error: " << e.what() << "\n";
    return 1;
  }
}
