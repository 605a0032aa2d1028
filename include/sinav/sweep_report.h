// The report of `sinav sweep --report` (docs/sweeps.md): the finished cells of a plan grouped by
// config and variant, with 95% confidence intervals across seeds and every seed's success curve.
#pragma once

#include "sinav/io/sweep_plan.h"
#include "sinav/report.h"

namespace sinav {

// A cell's run directory: done (summary.json written), partial (progress.csv only), pending.
enum class SweepCellState { kPending, kPartial, kDone };
SweepCellState sweep_cell_state(const SweepCell& cell);
const char* sweep_cell_state_name(SweepCellState state);

// One row per (config, variant) over its finished cells: final training success, how many
// converged (the run's train.converge_* keys; 0.95 for 20 updates when it sets none) and when,
// env steps and training minutes; unfinished cells are named in the table's note. Draws the
// curves into plan.out/success_curves.png and writes plan.out/report.md and report.html.
ReportPage write_sweep_report(const SweepPlan& plan);

}  // namespace sinav
