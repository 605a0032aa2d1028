// `sinav calibrate PLAN.yaml`: measures candidate worlds (docs/calibration.md) and prints the
// tables in Markdown.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "sinav/base/files.h"
#include "sinav/eval/calibration.h"
#include "status_line.h"

namespace sinav::cli {
namespace {

struct CalibrateArgs {
  std::string plan;
  int episodes = 0;  // 0: the plan's
  std::string out;
  bool quiet = false;
};

// Where --out can be written, checked before the minutes of work that precede the write.
void check_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError("--out " + path + " is a directory, not a file");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw UsageError("--out " + path + ": the directory " + parent.string() + " does not exist");
  }
}

int run_calibrate(const CalibrateArgs& args) {
  std::optional<OutputFileLock> lock;  // one writer per output file
  if (!args.out.empty()) {
    check_output_file(args.out);
    lock.emplace(args.out);
  }
  CalibrationPlan plan = load_calibration_plan(args.plan);
  if (args.episodes > 0) plan.episodes = args.episodes;
  StatusLine status(args.quiet, 0.0);
  size_t world = 0;
  const auto results = run_calibration(plan, [&](const std::string& name) {
    status.show("calibrate: world " + std::to_string(++world) + "/" +
                    std::to_string(plan.worlds.size()) + " " + name,
                true);
  });
  status.finish();
  const std::string text = calibration_markdown(plan, results);
  if (args.out.empty()) {
    std::cout << text;
    return 0;
  }
  write_file_atomic(args.out, text);
  std::cerr << "calibrate: wrote " << args.out << "\n";
  return 0;
}

}  // namespace

void add_calibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* sub =
      app.add_subcommand("calibrate", "Measure candidate worlds with the crowd alone and with "
                                      "the straight and orca robots (docs/calibration.md)");
  sub->add_option("plan", args->plan, "calibration plan (e.g. configs/calibration.yaml)")
      ->required();
  add_episodes_option(sub, &args->episodes,
                      "episodes per scenario and robot (default: the plan's)", 0);
  add_path_option(sub, "--out", &args->out, "write the Markdown tables to this file");
  sub->add_flag("--quiet", args->quiet, "no progress line");
  register_command(sub, [args] { return run_calibrate(*args); });
}

}  // namespace sinav::cli
