// The report of `sinav sweep --report` (docs/sweeps.md): the finished cells of a plan grouped by
// config and variant, with 95% confidence intervals across seeds and every seed's success curve.
#pragma once

#include <vector>

#include "sinav/eval/adaptation.h"
#include "sinav/eval/metrics.h"
#include "sinav/io/sweep_plan.h"
#include "sinav/report/report.h"

namespace sinav {

// One robot without learning in the world of one variant, beside the learned ones.
struct SweepBaseline {
  std::string variant;
  std::string policy;                    // straight | orca
  std::vector<ScenarioMetrics> metrics;  // one per plan.eval scenario
  AdaptationResult adaptation;           // when plan.eval.adaptation
};

// One row per (config, variant) over its trained cells (sweep_cell_status): final training
// success, how many converged (the run's train.converge_* keys; 0.95 for 20 updates when it sets
// none) and when, env steps and training minutes; unfinished, stale and damaged cells are named,
// with the reason, in the table's note. When the plan
// evaluates, a second table per (config, variant, scenario) over the evaluated cells, with
// `baselines` (evaluate_sweep_baselines) beside them; with eval.adaptation a third, the
// benchmark's slopes per (config, variant, family). Draws the curves into
// plan.out/success_curves.png and writes plan.out/report.md and report.html.
ReportPage write_sweep_report(const SweepPlan& plan,
                              const std::vector<SweepBaseline>& baselines = {});

}  // namespace sinav
