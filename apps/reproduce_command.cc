// `sinav reproduce`: the main job. Trains the socially integrated policy and the socially aware
// baselines (k = 0 and k = 15), evaluates them on the paper's scenarios and writes a report with
// Table II beside the paper's numbers, training curves and Fig. 6-style figures. Finished
// trainings in the output directory are reused; killed ones are resumed.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <variant>

#include "commands.h"
#include "sinav/config_fields.h"
#include "sinav/eval_report.h"
#include "sinav/evaluate.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/progress_csv.h"
#include "sinav/policy_runner.h"
#include "sinav/report.h"
#include "sinav/viz/figure.h"
#include "sinav/viz/plot.h"
#include "sinav/viz/replay_html.h"

#ifdef SINAV_WITH_TORCH
#include "rl/trainer.h"
#endif

namespace sinav::cli {
namespace {

namespace fs = std::filesystem;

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
};

struct Method {
  const char* key;
  const char* label;
  const char* config;
};
const Method kMethods[] = {
    {"sa_k0", "SA (k=0)", "socially_aware_k0.yaml"},
    {"sa_k15", "SA (k=15)", "socially_aware_k15.yaml"},
    {"si", "Ours (SI)", "socially_integrated.yaml"},
};
const char* kScenarios[] = {"circle_crossing_ho", "circle_crossing_he", "passing_prox",
                            "passing_noprox"};

// Both budgets train the paper's 2 M steps per run (below that the socially integrated robot
// does not learn here: 0.13 training success after 1 M steps, docs/results.md); quick trains one
// seed (about 7 minutes for the three methods on 2 cores), paper three.
long long budget_steps(const std::string& budget) {
  if (budget == "quick" || budget == "paper") return 2'000'000;
  throw UsageError("--budget must be quick or paper (got '" + budget + "')");
}
int budget_seeds(const std::string& budget) { return budget == "paper" ? 3 : 1; }

// The number under `key` of a JSON object, or `fallback` (missing file, not an object, no key).
double json_number(const nlohmann::json& j, const char* key, double fallback) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
  return j[key].get<double>();
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json();
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json();
  }
}

// A named scenario in the world a run was trained in: the config's simulator settings, human
// distribution and robot, and for the circle crossings its circle (goals, radius, spacing).
ScenarioSpec scenario_in_world(const std::string& name, const ExperimentConfig& cfg) {
  ScenarioSpec spec = scenario_by_name(name);
  const ScenarioSpec& trained = cfg.env.scenario;
  spec.sim = trained.sim;
  spec.humans = trained.humans;
  spec.robot = trained.robot;
  auto* circle = std::get_if<CircleCrossing>(&spec.kind);
  const auto* trained_circle = std::get_if<CircleCrossing>(&trained.kind);
  if (circle != nullptr && trained_circle != nullptr) {
    const ProxemicMode mode = circle->proxemics;
    *circle = *trained_circle;
    circle->proxemics = mode;
  }
  return spec;
}

// One line on the world of a run (docs/calibration.md).
std::string describe_world(const ExperimentConfig& cfg) {
  const SimConfig& s = cfg.env.scenario.sim;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "humans keep %.0f%% of their personal space from the robot (ORCA horizon %g s), "
                "%s, human-human rule %s",
                100.0 * s.human_robot_space, s.human_robot_horizon,
                s.human_at_goal == HumanAtGoal::kReturn ? "walk on from their goals"
                                                        : "stand at their goals",
                human_human_space_name(s.human_human_space));
  std::string out = buf;
  if (const auto* c = std::get_if<CircleCrossing>(&cfg.env.scenario.kind)) {
    out += std::string("; circle-crossing goals ") + circle_goals_names()[static_cast<int>(c->goals)];
  }
  return out + " (docs/calibration.md)";
}

// The departures of a shipped config from Table I, one sentence each.
std::vector<std::string> describe_deviations(const std::string& label, const ExperimentConfig& c) {
  std::vector<std::string> out;
  const double total = static_cast<double>(c.train.total_steps);
  if (c.train.reward_warmup_steps > 0) {
    char buf[400];
    std::snprintf(buf, sizeof(buf),
                  "%s: the personal-space penalty fades in over the first %.0f%% of training "
                  "(train.reward_warmup_steps = %lld); from then on the paper's reward.",
                  label.c_str(), 100.0 * c.train.reward_warmup_steps / total,
                  static_cast<long long>(c.train.reward_warmup_steps));
    out.push_back(buf);
  }
  if (c.train.world_warmup_steps > 0) {
    char buf[400];
    std::snprintf(buf, sizeof(buf),
                  "%s: humans keep their whole space from the robot until step %lld, then less "
                  "until step %lld (train.world_warmup_start/steps).",
                  label.c_str(), static_cast<long long>(c.train.world_warmup_start),
                  static_cast<long long>(c.train.world_warmup_steps));
    out.push_back(buf);
  }
  return out;
}

#ifdef SINAV_WITH_TORCH
// Trains one run unless a finished run with the same number of steps is there already. Its log
// goes to dir/train.log.
double train_or_reuse(const ExperimentConfig& cfg, const std::string& dir) {
  const nlohmann::json summary = read_json(dir + "/summary.json");
  if (json_number(summary, "steps", 0.0) >= static_cast<double>(cfg.train.total_steps) &&
      fs::exists(dir + "/model.pt")) {
    std::cerr << "reproduce: reusing " << dir << "\n";
    const nlohmann::json timing = read_json(dir + "/reproduce_timing.json");
    return json_number(timing, "train_seconds",
                       json_number(summary, "wall_seconds_this_process", 0.0));
  }
  rl::TrainOptions opt;
  opt.out_dir = dir;
  opt.resume = !rl::latest_checkpoint(dir + "/checkpoints").empty();
  opt.force = !opt.resume;
  {
    static std::mutex log_mutex;
    std::lock_guard<std::mutex> lock(log_mutex);
    std::cerr << "reproduce: " << (opt.resume ? "resuming " : "training ") << dir << " ("
              << cfg.train.total_steps << " steps, log " << dir << "/train.log)\n";
  }
  fs::create_directories(dir);
  std::ofstream log(dir + "/train.log", std::ios::app);
  opt.log = &log;
  const double before = json_number(read_json(dir + "/reproduce_timing.json"), "train_seconds", 0.0);
  const rl::TrainOutcome outcome = rl::run_training(cfg, opt);
  const double total = (opt.resume ? before : 0.0) + outcome.wall_seconds;
  std::ofstream(dir + "/reproduce_timing.json") << nlohmann::json{{"train_seconds", total}}.dump();
  return total;
}
#endif

int run_reproduce(const ReproduceArgs& args, const std::string& command_line) {
#ifndef SINAV_WITH_TORCH
  (void)args;
  (void)command_line;
  throw std::runtime_error("sinav reproduce needs training; this sinav was built without libtorch");
#else
  long long steps = budget_steps(args.budget);
  if (args.steps > 0) steps = args.steps;
  if (args.seeds < 0) throw UsageError("--seeds must be >= 1");
  const int seeds = args.seeds > 0 ? args.seeds : budget_seeds(args.budget);
  fs::create_directories(args.out + "/figures");
  fs::create_directories(args.out + "/eval");

  ReproduceReport report;
  report.budget = args.steps > 0 ? "custom (--steps)" : args.budget;
  report.steps_per_run = steps;
  report.episodes = args.episodes;
  report.command = command_line;
  report.machine = std::to_string(std::thread::hardware_concurrency()) + " hardware threads";

  // Every (method, seed) run, trained `jobs` at a time (one BLAS thread each), then evaluated.
  struct Run {
    size_t method;
    int seed;
    std::string dir;
    ExperimentConfig cfg;
    double train_seconds = 0.0;
  };
  std::vector<Run> runs;
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = args.jobs > 0 ? args.jobs : hardware;
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    const Method& method = kMethods[m];
    // A shorter (or longer) budget keeps the warm-ups' share of the shipped run.
    const ExperimentConfig as_shipped = load_experiment_config(args.configs + "/" + method.config);
    auto scaled = [&](int64_t v) {
      return std::to_string(static_cast<long long>(static_cast<double>(v) * steps /
                                                   static_cast<double>(as_shipped.train.total_steps)));
    };
    for (int seed = 0; seed < seeds; ++seed) {
      std::vector<std::string> overrides = {
          "train.total_steps=" + std::to_string(steps), "train.seed=" + std::to_string(seed),
          "train.reward_warmup_steps=" + scaled(as_shipped.train.reward_warmup_steps),
          "train.world_warmup_start=" + scaled(as_shipped.train.world_warmup_start),
          "train.world_warmup_steps=" + scaled(as_shipped.train.world_warmup_steps)};
      if (args.envs > 0) overrides.push_back("train.num_envs=" + std::to_string(args.envs));
      if (jobs > 1) overrides.push_back("train.threads=1");  // the cores go to parallel runs
      Run run{m, seed, args.out + "/train/" + method.key + "_seed" + std::to_string(seed),
              load_experiment_config(args.configs + "/" + method.config, overrides)};
      runs.push_back(std::move(run));
    }
  }
  {
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto worker = [&] {
      for (size_t i = next++; i < runs.size(); i = next++) {
        try {
          runs[i].train_seconds = train_or_reuse(runs[i].cfg, runs[i].dir);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
        }
      }
    };
    std::vector<std::thread> workers;
    for (int j = 1; j < std::min<int>(jobs, static_cast<int>(runs.size())); ++j) {
      workers.emplace_back(worker);
    }
    worker();
    for (std::thread& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
  }

  report.world = describe_world(runs.front().cfg);
  if (runs.front().cfg.policy.log_std_init != 0.0) {
    report.deviations.push_back(
        "Every policy starts with log-std " + std::to_string(runs.front().cfg.policy.log_std_init)
                                                  .substr(0, 4) +
        " (SB3's default 0: with it no policy learned here, docs/results.md).");
  }
  for (const Run& run : runs) {
    if (run.seed != 0) continue;
    for (const std::string& d : describe_deviations(kMethods[run.method].label, run.cfg)) {
      report.deviations.push_back(d);
    }
  }

  std::vector<Curve> curves;
  std::map<std::string, std::vector<EpisodeRecord>> figure_records;  // scenario -> per method
  std::vector<EpisodeRecord> replay_records;
  std::vector<std::string> replay_titles;
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    const Method& method = kMethods[m];
    MethodResults mr;
    mr.key = method.key;
    mr.label = method.label;
    for (const Run& run : runs) {
      if (run.method != m) continue;
      const int seed = run.seed;
      const std::string& dir = run.dir;
      mr.train_seconds.push_back(run.train_seconds);
      mr.run_dirs.push_back(dir);
      const ProgressColumns c = read_progress_csv(dir + "/progress.csv");
      mr.final_success_rate.push_back(c.success_rate.empty() ? 0.0 : c.success_rate.back());
      curves.push_back({std::string(method.label) + " seed " + std::to_string(seed), c.step,
                        c.success_rate});

      // Evaluate this seed's model on every scenario, in the world it was trained in.
      std::shared_ptr<PolicyRunner> runner = PolicyRunner::load(dir + "/model.pt");
      const RobotPolicy policy = model_robot_policy(runner, method.label);
      std::map<std::string, ScenarioMetrics> per_scenario;
      std::vector<ScenarioMetrics> evaluated;
      for (const char* scenario : kScenarios) {
        // evaluate() checks that the model fits the config (RobotPolicy::check_fits).
        const EnvConfig ecfg = eval_env_config(scenario_in_world(scenario, run.cfg), policy);
        EvalOptions eo;
        eo.episodes = args.episodes;
        eo.seed = args.eval_seed;
        eo.record_episodes = seed == 0 ? 1 : 0;
        EvalResult r = evaluate(ecfg, policy, eo);
        r.summary.scenario = scenario;
        per_scenario[scenario] = r.summary;
        evaluated.push_back(r.summary);
        write_episode_csv(args.out + "/eval/" + method.key + "_seed" + std::to_string(seed) + "_" +
                              scenario + ".csv",
                          r.episodes);
        if (!r.records.empty()) {
          figure_records[scenario].push_back(r.records[0]);
          replay_records.push_back(r.records[0]);
          replay_titles.push_back(std::string(scenario) + " — " + method.label);
        }
      }
      std::ofstream(args.out + "/eval/" + method.key + "_seed" + std::to_string(seed) + ".json")
          << scenario_metrics_json_array(evaluated) << "\n";
      mr.seeds.push_back(per_scenario);
      std::cerr << "reproduce: evaluated " << dir << "\n";
    }
    report.methods.push_back(mr);
  }

  // The robots without learning, in the same world: the floor a learned policy must beat.
  for (BaselinePolicy baseline : {BaselinePolicy::kStraight, BaselinePolicy::kOrca}) {
    MethodResults mr;
    mr.learned = false;
    mr.key = baseline == BaselinePolicy::kStraight ? "straight" : "orca";
    mr.label = mr.key + " (no learning)";
    const RobotPolicy policy = baseline_robot_policy(baseline);
    std::map<std::string, ScenarioMetrics> per_scenario;
    for (const char* scenario : kScenarios) {
      EvalOptions eo;
      eo.episodes = args.episodes;
      eo.seed = args.eval_seed;
      EvalResult r = evaluate(eval_env_config(scenario_in_world(scenario, runs.front().cfg), policy),
                              policy, eo);
      r.summary.scenario = scenario;
      per_scenario[scenario] = r.summary;
    }
    mr.seeds.push_back(per_scenario);
    report.methods.push_back(mr);
  }

  // Figures.
  plot_curves(curves, "Training success rate", "environment steps",
              "success rate (last 100 episodes)", args.out + "/figures/training_success.png");
  report.figures.push_back({"figures/training_success.png",
                            "Success rate during training (window of the last 100 episodes)."});
  std::vector<std::string> titles;
  for (const Method& m : kMethods) titles.push_back(m.label);
  for (const char* scenario : kScenarios) {
    const std::string path = std::string("figures/") + scenario + ".png";
    render_side_by_side(figure_records[scenario], titles, args.out + "/" + path);
    report.figures.push_back(
        {path, std::string(scenario) +
                   ", first evaluation episode, seed-0 models: personal spaces as faded discs, "
                   "red marks at violations (Fig. 6 style)."});
  }
  write_replay_html(replay_records, replay_titles, args.out + "/replay.html");

  std::ofstream(args.out + "/report.md") << report_markdown(report);
  std::ofstream(args.out + "/report.html") << report_html(report, args.out);
  std::cout << "reproduce: wrote " << args.out << "/report.md, " << args.out
            << "/report.html and " << args.out << "/replay.html\n";
  return 0;
#endif
}

}  // namespace

void add_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Train SI, SA k=0 and SA k=15, evaluate them and write the paper's Table II");
  sub->add_option("--budget", args->budget,
                  "quick (2 M steps per run, 1 seed: about 7 minutes on 2 cores) or paper (2 M "
                  "steps, 3 seeds)")
      ->capture_default_str();
  sub->add_option("--seeds", args->seeds, "training seeds per method (default: the budget's)");
  sub->add_option("--out", args->out, "output directory")->capture_default_str();
  add_episodes_option(sub, &args->episodes, "evaluation episodes per scenario")
      ->capture_default_str();
  add_seed_option(sub, "--eval-seed", &args->eval_seed, "seed of the evaluation episodes");
  sub->add_option("--configs", args->configs, "directory holding the experiment configs")
      ->capture_default_str();
  sub->add_option("--steps", args->steps, "env steps per run (overrides --budget)");
  sub->add_option("--envs", args->envs, "parallel envs per run (overrides the configs)");
  sub->add_option("--jobs", args->jobs,
                  "trainings at once, one thread each (default: one per hardware thread)");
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
