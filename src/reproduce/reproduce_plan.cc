// What `sinav reproduce` runs: the methods, the budgets, each run's config and the world lines
// of the report. No training here.
#include <cstdio>
#include <stdexcept>
#include <variant>

#include "sinav/config/config_fields.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/reproduce/reproduce.h"

namespace sinav {

// Both budgets train the paper's 2 M steps per run (below that the socially integrated robot
// does not learn here: 0.13 training success after 1 M steps, docs/results.md); quick trains one
// seed (about 7 minutes for the three methods on 2 cores), paper three.
ReproduceOptions reproduce_budget(const std::string& name) {
  if (name != "quick" && name != "paper") {
    throw std::invalid_argument("--budget must be quick or paper (got '" + name + "')");
  }
  ReproduceOptions o;
  o.budget = name;
  o.steps_per_run = 2'000'000;
  o.seeds = name == "paper" ? 3 : 1;
  return o;
}

const std::vector<ReproduceMethod>& reproduce_methods() {
  static const std::vector<ReproduceMethod> methods = {
      {"sa_k0", "SA (k=0)", "socially_aware_k0.yaml"},
      {"sa_k15", "SA (k=15)", "socially_aware_k15.yaml"},
      {"si", "Ours (SI)", "socially_integrated.yaml"},
  };
  return methods;
}

const std::vector<std::string>& reproduce_scenarios() {
  static const std::vector<std::string> scenarios = {"circle_crossing_ho", "circle_crossing_he",
                                                     "passing_prox",       "passing_noprox",
                                                     "standing_prox",      "standing_noprox"};
  return scenarios;
}

std::vector<ReproduceRun> plan_reproduction(const ReproduceOptions& options) {
  std::vector<ReproduceRun> runs;
  const std::vector<ReproduceMethod>& methods = reproduce_methods();
  for (size_t m = 0; m < methods.size(); ++m) {
    const std::string path = options.config_dir + "/" + methods[m].config;
    // A shorter (or longer) budget keeps the warm-ups' share of the shipped run.
    const ExperimentConfig as_shipped = load_experiment_config(path);
    auto scaled = [&](int64_t v) {
      return std::to_string(
          static_cast<long long>(static_cast<double>(v) * options.steps_per_run /
                                 static_cast<double>(as_shipped.train.total_steps)));
    };
    // --steps and --envs as the flags they are, so that an error names them (exit 2).
    std::vector<FlagOverride> flags = {
        {"--steps", "train.total_steps=" + std::to_string(options.steps_per_run)}};
    if (options.envs > 0) {
      flags.push_back({"--envs", "train.num_envs=" + std::to_string(options.envs)});
    }
    for (int seed = 0; seed < options.seeds; ++seed) {
      std::vector<std::string> overrides = {
          "train.seed=" + std::to_string(seed),
          "train.reward_warmup_steps=" + scaled(as_shipped.train.reward_warmup_steps),
          "train.world_warmup_start=" + scaled(as_shipped.train.world_warmup_start),
          "train.world_warmup_steps=" + scaled(as_shipped.train.world_warmup_steps)};
      if (options.jobs > 1)
        overrides.push_back("train.threads=1");  // the cores go to parallel runs
      ReproduceRun run;
      run.method = m;
      run.seed = seed;
      run.dir = options.out_dir + "/train/" + methods[m].key + "_seed" + std::to_string(seed);
      run.config = load_experiment_config(path, overrides, flags);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

ScenarioSpec scenario_in_world(const std::string& name, const ExperimentConfig& config) {
  ScenarioSpec spec = named_scenario(name);
  const ScenarioSpec& trained = config.env.scenario;
  spec.sim = trained.sim;
  spec.humans = trained.humans;
  spec.robot = trained.robot;
  if (std::holds_alternative<RecordedScene>(spec.kind)) spec.humans.unaware_share = 0.0;
  auto* circle = std::get_if<CircleCrossing>(&spec.kind);
  const auto* trained_circle = find_kind<CircleCrossing>(trained);
  if (circle != nullptr && trained_circle != nullptr) {
    const ProxemicMode mode = circle->proxemics;
    *circle = *trained_circle;
    circle->proxemics = mode;
  }
  return spec;
}

std::string describe_world(const ExperimentConfig& config) {
  const SimConfig& s = config.env.scenario.sim;
  char buf[512];
  std::snprintf(
      buf, sizeof(buf),
      "humans keep %.0f%% of their personal space from the robot (ORCA horizon %g s), "
      "%s, human-human rule %s",
      100.0 * s.human_robot_space, s.human_robot_horizon,
      s.human_at_goal == HumanAtGoal::kReturn ? "walk on from their goals" : "stand at their goals",
      human_human_space_name(s.human_human_space));
  std::string out = buf;
  if (const auto* c = find_kind<CircleCrossing>(config.env.scenario)) {
    out += "; circle-crossing goals " + circle_goals_names().name(c->goals);
  }
  return out + " (docs/calibration.md)";
}

std::vector<std::string> describe_deviations(const std::string& label,
                                             const ExperimentConfig& config) {
  std::vector<std::string> out;
  const TrainConfig& t = config.train;
  const double total = static_cast<double>(t.total_steps);
  if (t.reward_warmup_steps > 0) {
    char buf[400];
    std::snprintf(buf, sizeof(buf),
                  "%s: the personal-space penalty fades in over the first %.0f%% of training "
                  "(train.reward_warmup_steps = %lld); from then on the paper's reward.",
                  label.c_str(), 100.0 * t.reward_warmup_steps / total,
                  static_cast<long long>(t.reward_warmup_steps));
    out.push_back(buf);
  }
  if (t.world_warmup_steps > 0) {
    char buf[400];
    std::snprintf(buf, sizeof(buf),
                  "%s: humans keep their whole space from the robot until step %lld, then less "
                  "until step %lld (train.world_warmup_start/steps).",
                  label.c_str(), static_cast<long long>(t.world_warmup_start),
                  static_cast<long long>(t.world_warmup_steps));
    out.push_back(buf);
  }
  return out;
}

}  // namespace sinav
