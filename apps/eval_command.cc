// `sinav eval`: the Table II metrics of one policy on one or more scenarios.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "policy_arg.h"
#include "sinav/base/files.h"
#include "sinav/eval/adaptation_report.h"
#include "sinav/eval/eval_report.h"
#include "sinav/eval/evaluate.h"
#include "sinav/io/run_watch.h"
#include "sinav/io/scenario_catalogue.h"
#include "status_line.h"
#include "world_args.h"

namespace sinav::cli {
namespace {

struct EvalArgs {
  PolicyArgs policy;
  WorldArgs world{"circle_crossing_ho,circle_crossing_he"};  // --scenario: names, comma separated
  int episodes = 100;
  bool json = false;
  bool quiet = false;
  std::string out;
  bool adaptation = false;
  bool scenario_given = false;  // --scenario was typed
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "recorded") {  // every recorded scene, replayed and reactive (docs/recorded.md)
      for (const std::string& n : recorded_scene_names()) parts.push_back(n);
    } else if (!item.empty()) {
      parts.push_back(item);
    }
  }
  return parts;
}

// --adaptation: the benchmark's families (eval/adaptation.h) in the world of the --set keys.
int run_adaptation(const EvalArgs& args) {
  if (args.scenario_given) throw UsageError("--adaptation runs its own scenes: drop --scenario");
  if (args.world.humans != -1) throw UsageError("--adaptation runs its own scenes: drop --humans");
  const std::vector<AdaptationFamily> families =
      adaptation_families([&](const std::string& name) { return scenario_arg(name, args.world); });
  for (const AdaptationFamily& f : families) {
    check_planners_apply("--policy", args.policy.policy, args.policy.shield, f.scenario);
  }
  const RobotPolicy policy = load_robot_policy(args.policy);
  std::optional<RunDirLock> lock;  // one writer per output directory, as below
  if (!args.out.empty()) lock.emplace(args.out);
  AdaptationOptions opt;
  opt.episodes = args.episodes;
  opt.seed = args.world.seed;
  opt.stop = install_stop_signals();
  StatusLine status(args.quiet, 10.0);
  opt.on_episode = [&](const std::string& family, int done, int total) {
    status.show("eval --adaptation: " + family + " " + std::to_string(done) + "/" +
                std::to_string(total) + " episodes");
  };
  const AdaptationResult r = evaluate_adaptation(families, policy, opt);
  restore_stop_signals();
  status.finish();
  if (args.json) {
    std::cout << adaptation_json(r) << "\n";
  } else {
    print_adaptation_table(std::cout, r);
  }
  if (!args.out.empty()) write_adaptation_csv(args.out + "/adaptation.csv", r);
  if (r.interrupted) {
    std::cerr << "sinav eval: stopped; the families above are those finished\n";
    return stop_exit_code();
  }
  return 0;
}

int run_eval(const EvalArgs& args) {
  if (args.adaptation) return run_adaptation(args);
  const std::vector<std::string> names = split_commas(args.world.scenario);
  if (names.empty()) throw UsageError("--scenario needs at least one name");
  std::vector<ScenarioSpec> specs;
  for (const std::string& n : names) {
    specs.push_back(scenario_arg(n, args.world));
    check_planners_apply("--policy", args.policy.policy, args.policy.shield, specs.back());
  }
  const RobotPolicy policy = load_robot_policy(args.policy);
  // One writer per output directory: a second `eval --out` (or `train`) into it is refused.
  std::optional<RunDirLock> lock;
  if (!args.out.empty()) lock.emplace(args.out);

  // SIGINT / SIGTERM end the evaluation within a step: the episodes finished are printed and
  // written (not the one it was in), and the exit code says it was stopped.
  EvalOptions opt;
  opt.episodes = args.episodes;
  opt.seed = args.world.seed;
  opt.stop = install_stop_signals();
  StatusLine status(args.quiet, 10.0);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<ScenarioMetrics> all;
  bool stopped = false;
  for (size_t k = 0; k < specs.size() && !stopped; ++k) {
    const ScenarioSpec& spec = specs[k];
    opt.on_episode = [&](int done) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double total = static_cast<double>(specs.size()) * args.episodes;
      const double so_far = static_cast<double>(k) * args.episodes + done;
      status.show("eval: " + spec.name + " " + std::to_string(done) + "/" +
                  std::to_string(args.episodes) + " episodes (" +
                  short_count(so_far / std::max(s, 1e-9)) + "/s, ETA " +
                  short_duration((total - so_far) * s / so_far) + ")");
    };
    const EnvConfig cfg = eval_env_config(spec, policy);
    const EvalResult r = evaluate(cfg, policy, opt);
    stopped = r.interrupted;
    if (r.episodes.empty()) break;
    all.push_back(r.summary);
    if (!args.out.empty()) {
      std::string file = std::filesystem::path(spec.name).stem().string();
      write_episode_csv(args.out + "/episodes_" + file + ".csv", r.episodes);
    }
  }
  restore_stop_signals();
  status.finish();
  if (args.json) {
    std::cout << scenario_metrics_json_array(all) << "\n";
  } else {
    print_metrics_table(std::cout, all);
  }
  if (stopped) {
    std::cerr << "sinav eval: stopped; the metrics above are of the episodes finished ("
              << (all.empty() ? 0 : all.back().episodes) << " of " << args.episodes
              << " on the last scenario)\n";
    return stop_exit_code();
  }
  return 0;
}

}  // namespace

void add_eval(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand("eval", "Table II metrics of a policy on scenarios");
  add_policy_options(sub, &args->policy);
  add_world_options(sub, &args->world,
                    "scenario names, comma separated; `recorded`: the ten ETH/UCY scenes")
      ->each([args](const std::string&) { args->scenario_given = true; });
  sub->add_flag("--adaptation", args->adaptation,
                "the adaptation benchmark instead of --scenario: the robot's clearance over the "
                "humans' hidden r_prox (passing, standing, circle_crossing_he with --episodes; "
                "docs/adaptation.md)");
  add_episodes_option(sub, &args->episodes, "episodes per scenario")->capture_default_str();
  sub->add_flag("--json", args->json, "print a JSON array, one object per scenario");
  sub->add_flag("--quiet", args->quiet, "no progress line");
  add_path_option(sub, "--out", &args->out, "directory for per-episode CSV files");
  register_command(sub, [args] { return run_eval(*args); });
}

}  // namespace sinav::cli
