// The pipeline of `sinav reproduce`: train every planned run (reusing finished ones, resuming
// killed ones), evaluate the models and the robots without learning, draw, write the report.
#include "sinav/reproduce/reproduce.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>
#include <utility>

#include "sinav/base/files.h"
#include "sinav/base/machine.h"
#include "sinav/eval/adaptation_report.h"
#include "sinav/eval/eval_report.h"
#include "sinav/eval/evaluate.h"
#include "sinav/eval/shielded_policy.h"
#include "sinav/io/progress_csv.h"
#include "sinav/io/run_dir.h"
#include "sinav/io/run_watch.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/reproduce/reproduce_report.h"
#include "sinav/rl/policy_file.h"
#include "sinav/rl/torch_setup.h"
#include "sinav/rl/trainer.h"
#include "sinav/viz/figure.h"
#include "sinav/viz/plot.h"
#include "sinav/viz/replay_html.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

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

// Log lines from parallel trainings, one at a time.
class Log {
 public:
  explicit Log(std::ostream& out) : out_(out) {}
  void line(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    out_ << "reproduce: " << text << "\n" << std::flush;
  }

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

// Trains one run unless a finished run with the same number of steps is there already; returns
// its training wall time (summed over resumes). Its log goes to dir/train.log. A stop leaves a
// checkpoint that the next call resumes.
double train_or_reuse(const ExperimentConfig& cfg, const std::string& dir,
                      const std::atomic<bool>* stop, Log& log) {
  const RunDir run{dir};
  try {
    const RunSummary summary = read_run_summary(run.summary());
    if (summary.steps >= cfg.train.total_steps && fs::exists(run.model())) {
      log.line("reusing " + dir);
      const nlohmann::json timing = read_json(dir + "/reproduce_timing.json");
      return json_number(timing, "train_seconds", summary.wall_seconds_this_process);
    }
  } catch (const std::runtime_error&) {
    // No finished run here (or a damaged summary): train or resume it.
  }
  rl::TrainOptions opt = rl::continue_or_start(dir);
  log.line(std::string(opt.resume ? "resuming " : "training ") + dir + " (" +
           std::to_string(cfg.train.total_steps) + " steps, log " + dir + "/train.log)");
  fs::create_directories(dir);
  std::ofstream train_log(dir + "/train.log", std::ios::app);
  opt.log = &train_log;
  opt.stop = stop;
  const double before =
      json_number(read_json(dir + "/reproduce_timing.json"), "train_seconds", 0.0);
  const rl::TrainOutcome outcome = rl::run_training(cfg, opt);
  const double total = (opt.resume ? before : 0.0) + outcome.wall_seconds;
  if (outcome.interrupted) log.line("stopped " + dir + " at step " + std::to_string(outcome.steps));
  write_file_atomic(dir + "/reproduce_timing.json", nlohmann::json{{"train_seconds", total}}.dump());
  return total;
}

std::string run_label(const ReproduceRun& run) {
  return std::string(reproduce_methods()[run.method].key) + "_seed" + std::to_string(run.seed);
}

// Every run trained `jobs` at a time; returns each run's training seconds. The first failure is
// rethrown once all workers stopped. While they train, a watcher reports their progress.
std::vector<double> train_all(const std::vector<ReproduceRun>& runs,
                              const ReproduceOptions& options, Log& log) {
  std::vector<double> seconds(runs.size(), 0.0);
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;  // failure and watch
  RunWatch watch;
  auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  auto worker = [&] {
    for (size_t i = next++; i < runs.size() && !stopped(); i = next++) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        watch.add(run_label(runs[i]), runs[i].dir, runs[i].config.train.total_steps);
      }
      try {
        seconds[i] = train_or_reuse(runs[i].config, runs[i].dir, options.stop, log);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      watch.remove(run_label(runs[i]));
    }
  };
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    if (!options.progress) return;
    while (!finished.load()) {
      for (double waited = 0.0; waited < options.progress_seconds && !finished.load();
           waited += 0.05) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (!finished.load() && !watch.empty()) options.progress("reproduce: " + watch.line());
    }
  });
  std::vector<std::thread> workers;
  for (int j = 1; j < std::min<int>(options.jobs, static_cast<int>(runs.size())); ++j) {
    workers.emplace_back(worker);
  }
  worker();
  for (std::thread& w : workers) w.join();
  finished.store(true);
  watcher.join();
  if (failure) std::rethrow_exception(failure);
  return seconds;
}

// What the figures show: the first evaluation episode of each seed-0 model.
struct FigureEpisodes {
  std::map<std::string, std::vector<EpisodeRecord>> by_scenario;  // one per method
  std::vector<EpisodeRecord> replay;
  std::vector<std::string> replay_titles;
};

// One scenario's evaluation of `policy` in the world of `world`.
EvalResult evaluate_in_world(const std::string& scenario, const ExperimentConfig& world,
                             const RobotPolicy& policy, const ReproduceOptions& options,
                             int record_episodes) {
  EvalOptions eo;
  eo.episodes = options.episodes;
  eo.seed = options.eval_seed;
  eo.record_episodes = record_episodes;
  // evaluate() checks that the model fits the config (RobotPolicy::check_fits).
  EvalResult r = evaluate(eval_env_config(scenario_in_world(scenario, world), policy), policy, eo);
  r.summary.scenario = scenario;
  return r;
}

// The adaptation benchmark of `policy` in the world of `world` (eval/adaptation.h), written to
// `path`.
AdaptationResult adaptation_in_world(const ExperimentConfig& world, const RobotPolicy& policy,
                                     const ReproduceOptions& options, const std::string& path) {
  AdaptationOptions ao;
  ao.episodes = options.episodes;
  ao.seed = options.eval_seed;
  const AdaptationResult r = evaluate_adaptation(
      adaptation_families([&](const std::string& name) { return scenario_in_world(name, world); }),
      policy, ao);
  write_file_atomic(path, adaptation_json(r) + "\n");
  return r;
}

// Every seed of a learned method: training success, curves, its model on every scenario and
// the adaptation benchmark.
MethodResults evaluate_method(size_t m, const std::vector<ReproduceRun>& runs,
                              const std::vector<double>& train_seconds,
                              const ReproduceOptions& options, std::vector<Curve>* curves,
                              FigureEpisodes* figures, Log& log) {
  const ReproduceMethod& method = reproduce_methods()[m];
  MethodResults mr;
  mr.key = method.key;
  mr.label = method.label;
  for (size_t i = 0; i < runs.size(); ++i) {
    const ReproduceRun& run = runs[i];
    if (run.method != m) continue;
    const std::string seed = std::to_string(run.seed);
    mr.train_seconds.push_back(train_seconds[i]);
    mr.run_dirs.push_back(run.dir);
    const ProgressColumns c = read_progress_csv(RunDir{run.dir}.progress_csv());
    mr.final_success_rate.push_back(c.success_rate.empty() ? 0.0 : c.success_rate.back());
    curves->push_back({mr.label + " seed " + seed, c.step, c.success_rate});

    std::shared_ptr<PolicyRunner> runner = load_policy_runner(RunDir{run.dir}.model());
    const RobotPolicy policy = model_robot_policy(runner, method.label);
    const std::string prefix = options.out_dir + "/eval/" + method.key + "_seed" + seed;
    std::map<std::string, ScenarioMetrics> per_scenario;
    std::vector<ScenarioMetrics> evaluated;
    for (const std::string& scenario : reproduce_scenarios()) {
      const EvalResult r =
          evaluate_in_world(scenario, run.config, policy, options, run.seed == 0 ? 1 : 0);
      per_scenario[scenario] = r.summary;
      evaluated.push_back(r.summary);
      write_episode_csv(prefix + "_" + scenario + ".csv", r.episodes);
      if (!r.records.empty()) {
        figures->by_scenario[scenario].push_back(r.records[0]);
        figures->replay.push_back(r.records[0]);
        figures->replay_titles.push_back(scenario + " — " + method.label);
      }
    }
    write_file_atomic(prefix + ".json", scenario_metrics_json_array(evaluated) + "\n");
    mr.seeds.push_back(per_scenario);
    mr.adaptation.push_back(
        adaptation_in_world(run.config, policy, options, prefix + "_adaptation.json"));
    log.line("evaluated " + run.dir);
  }
  return mr;
}

// A robot without learning in the same world: the floor a learned policy must beat.
MethodResults evaluate_baseline(BaselinePolicy baseline, const ExperimentConfig& world,
                                const ReproduceOptions& options) {
  MethodResults mr;
  mr.learned = false;
  mr.key = baseline_policy_names().name(baseline);
  mr.label = mr.key + " (no learning)";
  const RobotPolicy policy = baseline_robot_policy(baseline);
  std::map<std::string, ScenarioMetrics> per_scenario;
  for (const std::string& scenario : reproduce_scenarios()) {
    per_scenario[scenario] = evaluate_in_world(scenario, world, policy, options, 0).summary;
  }
  mr.seeds.push_back(per_scenario);
  mr.adaptation.push_back(adaptation_in_world(
      world, policy, options, options.out_dir + "/eval/" + mr.key + "_adaptation.json"));
  return mr;
}

void write_figures(const std::vector<Curve>& curves, const FigureEpisodes& episodes,
                   const std::string& out, ReproduceReport* report) {
  plot_curves(curves, "Training success rate", "environment steps",
              "success rate (last 100 episodes)", out + "/figures/training_success.png");
  report->figures.push_back({"figures/training_success.png",
                             "Success rate during training (window of the last 100 episodes)."});
  // The quantitative Fig. 6: the robot's own clearance over the hidden r_prox.
  const std::pair<const char*, const char*> families[] = {
      {"passing", "distance from its start-goal line when passing a human (m)"},
      {"standing", "closest distance from where the nearer human stood (m)"}};
  for (const auto& [family, y_label] : families) {
    const std::string path = std::string("figures/adaptation_") + family + ".png";
    plot_curves(adaptation_curves(report->methods, family),
                std::string("Adaptation, ") + family + " pair (mean over seeds)",
                "the humans' hidden r_prox (m)", y_label, out + "/" + path);
    report->figures.push_back(
        {path, std::string("Adaptation, ") + family +
                   ": the robot's own clearance at each hidden r_prox, one line per robot. A "
                   "fixed bubble is flat; keeping each person's space rises by 1 m per m."});
  }
  std::vector<std::string> titles;
  for (const ReproduceMethod& m : reproduce_methods()) titles.push_back(m.label);
  for (const std::string& scenario : reproduce_scenarios()) {
    const std::string path = "figures/" + scenario + ".png";
    const auto it = episodes.by_scenario.find(scenario);
    render_side_by_side(
        it == episodes.by_scenario.end() ? std::vector<EpisodeRecord>{} : it->second, titles,
        out + "/" + path);
    report->figures.push_back(
        {path, scenario +
                   ", first evaluation episode, seed-0 models: personal spaces as faded discs, "
                   "red marks at violations (Fig. 6 style)."});
  }
  write_replay_html(episodes.replay, episodes.replay_titles, out + "/replay.html");
}

// The recorded pedestrians' table without its rows.
ReportTable recorded_table(int seeds, int episodes) {
  ReportTable t;
  t.title = "Recorded pedestrians (ETH/UCY): " +
            (seeds == 1 ? std::string("seed-0 models")
                        : "the models of " + std::to_string(seeds) + " seeds") +
            ", " + std::to_string(episodes) + " episodes per scene";
  t.header = {"robot",
              "scene",
              "success",
              "collisions",
              "of them newcomers",
              "of them appeared on it",
              "timeouts",
              "violations (entries)",
              "closest approach (m)",
              "time ratio robot"};
  t.note =
      "replay: the recorded people walk their tracks and never avoid the robot; _reactive: "
      "they follow their tracks by ORCA with personal space and give way. `still` stands at "
      "its start (nobody passes within 1 m of it: the floor is 0 collisions). "
      "`oracle` knows the people's future and plans the earliest collision-free crossing "
      "(holonomic; replay only): its timeouts are the floor of collisions plus timeouts. "
      "`oracle_seen` knows the future of the people it has seen but not who will appear: its "
      "collisions are what this planner leaves with perfect prediction of the people in view. "
      "`predictive` replans every step with people at their current velocity. "
      "Newcomers: people in the scene for less than 1 s when hit; appeared on it: hit at the "
      "step they came into view, which no robot that sees only the present can avoid. `+ shield`: "
      "the SI models and `straight` with the safety shield (sinav eval --shield). With several "
      "seeds, a learned method's cells are the mean ± the 95 % confidence half-width across its "
      "seeds' models. docs/recorded.md";
  return t;
}

// A row's robot among the recorded people: one policy per seed (one for a robot without
// learning). The oracles plan holonomic, among replayed people only (they cannot foresee people
// who react to them).
struct RecordedRobot {
  std::string label;
  std::vector<RobotPolicy> seeds;
  bool holonomic_replay_only = false;
  size_t seed0 = 0;  // which of `seeds` is the seed-0 model (the figures draw it)
};

// The learned methods, SI with the shield, `straight` with the shield and the robots without
// learning; the first *drawn of them (the learned ones and SI with the shield) are in the figures.
std::vector<RecordedRobot> recorded_robots(const std::vector<ReproduceRun>& runs, size_t* drawn) {
  std::vector<RecordedRobot> robots;
  // SI and, to tell what the shield does from what the model learned, `straight` with the
  // safety shield.
  std::vector<RecordedRobot> shielded;
  for (size_t m = 0; m < reproduce_methods().size(); ++m) {  // as evaluate_method: by method
    const ReproduceMethod& method = reproduce_methods()[m];
    RecordedRobot learned{method.label, {}};
    for (const ReproduceRun& run : runs) {
      if (run.method != m) continue;
      if (run.seed == 0) learned.seed0 = learned.seeds.size();
      learned.seeds.push_back(
          model_robot_policy(load_policy_runner(RunDir{run.dir}.model()), method.label));
    }
    if (learned.seeds.empty()) continue;
    if (std::string(method.key) == "si") {
      RecordedRobot with_shield{std::string(method.label) + " + shield", {}};
      with_shield.seed0 = learned.seed0;
      for (const RobotPolicy& p : learned.seeds) with_shield.seeds.push_back(shielded_policy(p));
      shielded.push_back(std::move(with_shield));
    }
    robots.push_back(std::move(learned));
  }
  *drawn = robots.size() + shielded.size();
  shielded.push_back(
      {"straight + shield", {shielded_policy(baseline_robot_policy(BaselinePolicy::kStraight))}});
  robots.insert(robots.end(), shielded.begin(), shielded.end());
  for (BaselinePolicy b :
       {BaselinePolicy::kStraight, BaselinePolicy::kOrca, BaselinePolicy::kStill,
        BaselinePolicy::kPredictive, BaselinePolicy::kOracleSeen, BaselinePolicy::kOracle}) {
    const bool oracle = b == BaselinePolicy::kOracle || b == BaselinePolicy::kOracleSeen;
    robots.push_back({baseline_policy_names().name(b), {baseline_robot_policy(b)}, oracle});
  }
  return robots;
}

// One figure per scene, its replayed people: the first episode of each drawn robot.
void write_recorded_figures(const std::map<std::string, std::vector<EpisodeRecord>>& figures,
                            const std::vector<std::string>& titles, const ReproduceOptions& options,
                            ReproduceReport* report) {
  for (const auto& [scene, records] : figures) {
    if (scene.find("_reactive") != std::string::npos) continue;
    const std::string path = "figures/recorded_" + scene + ".png";
    render_side_by_side(records, titles, options.out_dir + "/" + path);
    report->figures.push_back({path, scene + " (replay), first evaluation episode of the seed-0 "
                                             "models (and of SI with the shield) among the "
                                             "recorded people."});
  }
}

// The recorded pedestrians (docs/recorded.md): every method with the model of each seed and the
// robots without learning on the five ETH/UCY scenes, people replayed and reactive, in the trained
// world's settings; one figure per scene (the first episode, the seed-0 models side by side).
ReportTable evaluate_recorded(const std::vector<ReproduceRun>& runs,
                              const ReproduceOptions& options, ReproduceReport* report, Log& log) {
  int seeds = 0;
  for (const ReproduceRun& run : runs) seeds = std::max(seeds, static_cast<int>(run.seed) + 1);
  ReportTable t = recorded_table(seeds, options.episodes);
  size_t drawn = 0;
  const std::vector<RecordedRobot> robots = recorded_robots(runs, &drawn);
  const ExperimentConfig& world = runs.front().config;
  ExperimentConfig holonomic = world;
  holonomic.env.scenario.sim.kinematics = Kinematics::kHolonomic;
  std::map<std::string, std::vector<EpisodeRecord>> figures;
  for (const std::string& scene : recorded_scene_names()) {
    const bool reactive = scene.find("_reactive") != std::string::npos;
    for (size_t k = 0; k < robots.size(); ++k) {
      const RecordedRobot& robot = robots[k];
      if (robot.holonomic_replay_only && reactive) continue;
      std::vector<ScenarioMetrics> per_seed;
      for (size_t s = 0; s < robot.seeds.size(); ++s) {
        const bool draw = k < drawn && s == robot.seed0;  // the seed-0 model's first episode
        const EvalResult r =
            evaluate_in_world(scene, robot.holonomic_replay_only ? holonomic : world,
                              robot.seeds[s], options, draw ? 1 : 0);
        per_seed.push_back(r.summary);
        if (!r.records.empty()) figures[scene].push_back(r.records[0]);
      }
      t.rows.push_back(recorded_table_row(robot.label, scene, per_seed));
    }
    log.line("evaluated the recorded scene " + scene);
  }
  std::vector<std::string> titles;
  for (size_t k = 0; k < drawn; ++k) titles.push_back(robots[k].label);
  write_recorded_figures(figures, titles, options, report);
  return t;
}

}  // namespace

ReproduceOutputs run_reproduction(const ReproduceOptions& options, std::ostream& out) {
  Log log(out);
  const std::vector<ReproduceRun> runs = plan_reproduction(options);
  if (runs.empty()) throw std::invalid_argument("reproduce: no runs (seeds must be >= 1)");
  fs::create_directories(options.out_dir + "/figures");
  fs::create_directories(options.out_dir + "/eval");

  ReproduceReport report;
  report.budget = options.budget;
  report.steps_per_run = options.steps_per_run;
  report.episodes = options.episodes;
  report.command = options.command;
  report.machine = describe_machine() + ", " + rl::detect_blas().describe();

  const std::vector<double> train_seconds = train_all(runs, options, log);
  if (options.stop != nullptr && options.stop->load()) {
    ReproduceOutputs stopped;
    stopped.stopped = true;
    return stopped;
  }

  const ExperimentConfig& world = runs.front().config;
  report.world = describe_world(world);
  if (world.policy.log_std_init != 0.0) {
    report.deviations.push_back(
        "Every policy starts with log-std " +
        std::to_string(world.policy.log_std_init).substr(0, 4) +
        " (SB3's default 0: with it no policy learned here, docs/results.md).");
  }
  for (const ReproduceRun& run : runs) {
    if (run.seed != 0) continue;
    for (const std::string& d :
         describe_deviations(reproduce_methods()[run.method].label, run.config)) {
      report.deviations.push_back(d);
    }
  }

  std::vector<Curve> curves;
  FigureEpisodes episodes;
  for (size_t m = 0; m < reproduce_methods().size(); ++m) {
    report.methods.push_back(
        evaluate_method(m, runs, train_seconds, options, &curves, &episodes, log));
  }
  for (BaselinePolicy baseline : {BaselinePolicy::kStraight, BaselinePolicy::kOrca}) {
    report.methods.push_back(evaluate_baseline(baseline, world, options));
  }
  write_figures(curves, episodes, options.out_dir, &report);
  report.extra_tables.push_back(adaptation_table(report.methods));
  report.extra_tables.push_back(evaluate_recorded(runs, options, &report, log));

  ReproduceOutputs paths{options.out_dir + "/report.md", options.out_dir + "/report.html",
                         options.out_dir + "/replay.html"};
  write_file_atomic(paths.report_md, report_markdown(report));
  write_file_atomic(paths.report_html, report_html(report, options.out_dir));
  return paths;
}

}  // namespace sinav
