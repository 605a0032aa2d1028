// A sweep plan (`sinav sweep PLAN.yaml`, docs/sweeps.md): base configs x variants x seeds, each
// cell one ordinary `sinav train` run directory.
//
//   name: rv_ablation
//   out: runs/sweeps/rv_ablation        # run directories go under here (relative: to the cwd)
//   configs: [../socially_integrated.yaml]   # relative to the plan's directory
//   seeds: 15                           # seeds 0..14, or a list [0, 4, 9]
//   set: [train.threads=1]              # overrides for every cell
//   variants:                           # optional; default one variant "base"
//     - {name: rv}
//     - {name: no_rv, set: [reward.R_v=0]}
//   eval:                               # optional: evaluate every trained model (eval.json)
//     scenarios: [circle_crossing_ho, circle_crossing_he]   # in the cell's own world
//     episodes: 100
//     seed: 1000
//     adaptation: true                  # also the adaptation benchmark (adaptation.json)
//
// Cell i (0-based) is config i / (V·S), variant (i / S) % V, seed index i % S; its run directory
// is OUT/CONFIG_STEM/VARIANT/seedSEED.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/name_table.h"
#include "sinav/config/experiment_config.h"

namespace sinav {

struct SweepCell {
  int64_t index = 0;
  std::string config_path;  // as resolved (relative to the plan's directory)
  std::string config_name;  // its file stem
  std::string variant;
  uint64_t seed = 0;
  std::vector<std::string> overrides;  // plan set + variant set + train.seed
  std::string run_dir;
};

// What every cell's model is evaluated on once trained (the cell's RUN_DIR/eval.json), and the
// robots without learning beside them in the report.
struct SweepEval {
  std::vector<std::string> scenarios;  // empty: no evaluation
  int episodes = 100;
  uint64_t seed = 1000;
  // Also the adaptation benchmark (eval/adaptation.h; RUN_DIR/adaptation.json), its circle
  // crossing with `episodes` episodes from `seed`.
  bool adaptation = false;
  bool enabled() const { return !scenarios.empty(); }
};

// A plan as read: its cells are computed on demand (a plan of 10^6 cells holds no list of them).
struct SweepPlan {
  std::string path;
  std::string name;
  std::string out;
  std::vector<std::string> configs;   // resolved paths
  std::vector<std::string> variants;  // names
  std::vector<std::vector<std::string>> variant_sets;
  std::vector<std::string> set;       // for every cell
  std::vector<uint64_t> seeds;
  SweepEval eval;

  int64_t num_cells() const;
  // Cell `index` in [0, num_cells()); throws std::out_of_range otherwise.
  SweepCell cell(int64_t index) const;
};

// Strict reading of the plan itself (unknown keys, wrong types, duplicate variant names, names
// that are not plain directory names are errors naming file:line). No config is loaded here.
SweepPlan load_sweep_plan(const std::string& path);
// The same from text; `path` names it in errors and its directory resolves the configs.
SweepPlan parse_sweep_plan(const std::string& text, const std::string& path);

// Loads the config of every (config, variant) once, so a bad override fails here naming a cell;
// `sinav sweep --task` checks only its own cell.
void check_sweep_plan(const SweepPlan& plan);

// The experiment config of one cell. Errors name the plan and the cell.
ExperimentConfig sweep_cell_config(const SweepCell& cell);

// Where a cell's evaluation goes (RUN_DIR/eval.json).
std::string sweep_eval_path(const SweepCell& cell);

// A cell's run directory:
//   pending  nothing trained yet
//   partial  training started (progress.csv), not finished
//   trained  finished (summary.json intact), the plan evaluates and eval.json (or, when it asks
//            for the benchmark, adaptation.json) is not there yet
//   done     finished (and evaluated when the plan evaluates)
//   stale    it holds a run of another config than the cell's (the plan was changed since)
//   damaged  summary.json, progress.csv, config.yaml or eval.json cannot be read
enum class SweepCellState { kPending, kPartial, kTrained, kDone, kStale, kDamaged };
struct SweepCellStatus {
  SweepCellState state = SweepCellState::kPending;
  std::string why;  // for stale and damaged: what differs or what is unreadable
};
SweepCellStatus sweep_cell_status(const SweepPlan& plan, const SweepCell& cell);
inline SweepCellState sweep_cell_state(const SweepPlan& plan, const SweepCell& cell) {
  return sweep_cell_status(plan, cell).state;
}
const NameTable<SweepCellState>& sweep_cell_state_names();
inline const char* sweep_cell_state_name(SweepCellState state) {
  return sweep_cell_state_names().c_str(state);
}

}  // namespace sinav
