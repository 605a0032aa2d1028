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
//
// Cell i (0-based) is config i / (V·S), variant (i / S) % V, seed index i % S; its run directory
// is OUT/CONFIG_STEM/VARIANT/seedSEED.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/experiment_config.h"

namespace sinav {

struct SweepCell {
  int index = 0;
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
  bool enabled() const { return !scenarios.empty(); }
};

struct SweepPlan {
  std::string name;
  std::string out;
  std::vector<std::string> configs;
  std::vector<std::string> variants;
  std::vector<uint64_t> seeds;
  SweepEval eval;
  std::vector<SweepCell> cells;
};

// Strict reading (unknown keys, wrong types, duplicate variant names are errors naming
// file:line); every cell's config is loaded once, so a bad override fails here, naming the cell.
SweepPlan load_sweep_plan(const std::string& path);

// The experiment config of one cell.
ExperimentConfig sweep_cell_config(const SweepCell& cell);

// Where a cell's evaluation goes (RUN_DIR/eval.json).
std::string sweep_eval_path(const SweepCell& cell);

}  // namespace sinav
