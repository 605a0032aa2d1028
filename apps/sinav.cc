// The sinav command line: thin, parses arguments and calls the library.
// Exit codes: 0 ok, 1 runtime error (including bad file contents), 2 usage error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "sinav/io/config_yaml.h"

namespace {

// Output that never reached its file (stdout redirected to a full disk or /dev/full) is a failure:
// flushes both streams and returns false when either reports an error.
bool stdout_written() {
  std::cout.flush();
  const bool cpp_ok = !std::cout.fail();
  const bool c_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  return cpp_ok && c_ok;
}

}  // namespace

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
    const int code = sinav::cli::run_selected(app);
    if (!stdout_written()) {
      std::cerr << "sinav: error: cannot write to standard output (disk full or closed?)\n";
      return 1;
    }
    return code;
  } catch (const sinav::cli::UsageError& e) {
    std::cerr << "sinav: usage error: " << e.what() << "\n";
    return 2;
  } catch (const sinav::OverrideError& e) {
    // A --set value or a flag the user typed (one rule for every command: exit 2).
    std::cerr << "sinav: usage error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sinav: error: " << e.what() << "\n";
    return 1;
  }
}
