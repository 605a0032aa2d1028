// `sinav calibrate PLAN.yaml`: measures candidate worlds (docs/calibration.md) and prints the
// tables in Markdown.
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sinav/calibration.h"

namespace sinav::cli {
namespace {

struct CalibrateArgs {
  std::string plan;
  int episodes = 0;  // 0: the plan's
  std::string out;
};

int run_calibrate(const CalibrateArgs& args) {
  CalibrationPlan plan = load_calibration_plan(args.plan);
  if (args.episodes > 0) plan.episodes = args.episodes;
  const auto results = run_calibration(
      plan, [](const std::string& name) { std::cerr << "calibrate: " << name << "\n"; });
  const std::string text = calibration_markdown(plan, results);
  if (args.out.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream out(args.out);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(args.out + ": cannot write");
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
  sub->add_option("--out", args->out, "write the Markdown tables to this file");
  register_command(sub, [args] { return run_calibrate(*args); });
}

}  // namespace sinav::cli
