#include "sinav/reproduce/sweep_eval.h"

#include <filesystem>
#include <memory>

#include "sinav/base/files.h"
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

}  // namespace

void evaluate_sweep_cell(const SweepPlan& plan, const SweepCell& cell) {
  const ExperimentConfig config = sweep_cell_config(cell);
  std::shared_ptr<PolicyRunner> runner = load_policy_runner(RunDir{cell.run_dir}.model());
  const RobotPolicy policy = model_robot_policy(runner, cell.config_name + "/" + cell.variant);
  const std::vector<ScenarioMetrics> metrics = evaluate_on_plan(plan.eval, config, policy);
  write_file_atomic(sweep_eval_path(cell), scenario_metrics_json_array(metrics) + "\n");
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
      out.push_back({variant, policy.name, evaluate_on_plan(plan.eval, world, policy)});
    }
  }
  return out;
}

}  // namespace sinav
