// The evaluation half of a sweep (docs/sweeps.md): once a cell has trained, its model is
// evaluated on the plan's `eval` scenarios in the cell's own world and the metrics go to
// RUN_DIR/eval.json; the report sets the robots without learning (straight, orca) beside them,
// evaluated in the world of each variant. Needs the trainer's model loader (a build with
// libtorch).
#pragma once

#include <string>
#include <vector>

#include "sinav/io/sweep_plan.h"
#include "sinav/report/sweep_report.h"

namespace sinav {

// Evaluates RUN_DIR/model.pt on plan.eval's scenarios and writes RUN_DIR/eval.json atomically.
// Throws std::runtime_error naming the model or the file.
void evaluate_sweep_cell(const SweepPlan& plan, const SweepCell& cell);

// The robots without learning in the world of every variant (its first config's cell).
std::vector<SweepBaseline> evaluate_sweep_baselines(const SweepPlan& plan);

}  // namespace sinav
