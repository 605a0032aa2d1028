#include "sinav/reproduce/sweep_eval.h"

#include <filesystem>
#include <memory>

#include "sinav/base/files.h"
#include "sinav/eval/adaptation_report.h"
#include "sinav/eval/eval_report.h"
#include "sinav/eval/evaluate.h"
#include "sinav/io/run_dir.h"
#include "sinav/reproduce/reproduce.h"
#include "sinav/rl/policy_file.h"

namespace sinav {
namespace {

// Every plan.eval scenario of `policy` in the world of `world`.
std::vector<ScenarioMetrics> evaluate_on_plan(const SweepEval& plan_eval,
                                              const ExperimentConfig& world,
                                              const RobotPolicy& policy) {
  EvalOptions options;
  options.episodes = plan_eval.episodes;
  options.seed = plan_eval.seed;
  std::vector<ScenarioMetrics> out;
  for (const std::string& scenario : plan_eval.scenarios) {
    EvalResult r =
        evaluate(eval_env_config(scenario_in_world(scenario, world), policy), policy, options);
    r.summary.scenario = scenario;
    out.push_back(r.summary);
  }
  return out;
}

// The adaptation benchmark of `policy` in the world of `world`.
AdaptationResult adaptation_on_plan(const SweepEval& plan_eval, const ExperimentConfig& world,
                                    const RobotPolicy& policy) {
  AdaptationOptions options;
  options.episodes = plan_eval.episodes;
  options.seed = plan_eval.seed;
  return evaluate_adaptation(
      adaptation_families([&](const std::string& name) { return scenario_in_world(name, world); }),
      policy, options);
}

}  // namespace

void evaluate_sweep_cell(const SweepPlan& plan, const SweepCell& cell) {
  const ExperimentConfig config = sweep_cell_config(cell);
  std::shared_ptr<PolicyRunner> runner = load_policy_runner(RunDir{cell.run_dir}.model());
  const RobotPolicy policy = model_robot_policy(runner, cell.config_name + "/" + cell.variant);
  const std::vector<ScenarioMetrics> metrics = evaluate_on_plan(plan.eval, config, policy);
  write_file_atomic(sweep_eval_path(cell), scenario_metrics_json_array(metrics) + "\n");
  if (plan.eval.adaptation) {
    write_file_atomic(RunDir{cell.run_dir}.adaptation(),
                      adaptation_json(adaptation_on_plan(plan.eval, config, policy)) + "\n");
  }
}

std::vector<SweepBaseline> evaluate_sweep_baselines(const SweepPlan& plan) {
  std::vector<SweepBaseline> out;
  if (!plan.eval.enabled()) return out;
  for (size_t v = 0; v < plan.variants.size(); ++v) {
    const std::string& variant = plan.variants[v];
    // The variant's first cell (of the first config) gives its world.
    const SweepCell first = plan.cell(static_cast<int64_t>(v * plan.seeds.size()));
    const ExperimentConfig world = sweep_cell_config(first);
    for (BaselinePolicy b : {BaselinePolicy::kStraight, BaselinePolicy::kOrca}) {
      const RobotPolicy policy = baseline_robot_policy(b);
      SweepBaseline baseline{variant, policy.name, evaluate_on_plan(plan.eval, world, policy), {}};
      if (plan.eval.adaptation) baseline.adaptation = adaptation_on_plan(plan.eval, world, policy);
      out.push_back(std::move(baseline));
    }
  }
  return out;
}

}  // namespace sinav
