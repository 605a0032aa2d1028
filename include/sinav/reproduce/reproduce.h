// `sinav reproduce`, the main job, as a library: trains the socially integrated policy and the
// socially aware baselines (k = 0 and k = 15) on every seed, evaluates them and the robots
// without learning (straight, orca) on the paper's scenarios in the world they were trained in,
// and writes a report with Table II beside the paper's numbers, training curves, Fig. 6-style
// figures and an HTML replay. Finished trainings in the output directory are reused; killed
// ones are resumed. Needs the trainer (a build with libtorch).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "sinav/config/experiment_config.h"
#include "sinav/env/scenario.h"

namespace sinav {

struct ReproduceOptions {
  std::string budget = "quick";  // as the report names it: quick | paper | custom (--steps)
  long long steps_per_run = 2'000'000;
  int seeds = 1;  // training seeds per method: 0 .. seeds - 1
  std::string out_dir = "runs/reproduce";
  std::string config_dir;  // holds the methods' configs (reproduce_methods())
  int episodes = 100;      // evaluation episodes per scenario
  uint64_t eval_seed = 1000;
  int envs = -1;        // parallel envs per run; -1: the configs'
  int jobs = 1;         // trainings at once (more than one: one thread each)
  std::string command;  // the command line, printed in the report
  // Once set (a stop signal), the trainings checkpoint and return; run_reproduction returns with
  // `stopped` and the next call resumes them.
  const std::atomic<bool>* stop = nullptr;
  // Called about every `progress_seconds` while runs train with a line on each of them
  // (steps, rate, ETA, success; io/run_watch.h). Unset: no line.
  std::function<void(const std::string&)> progress;
  double progress_seconds = 1.0;
};

// A named budget's options (quick: 2 M steps and 1 seed; paper: 2 M steps and 3 seeds). Throws
// std::invalid_argument for another name.
ReproduceOptions reproduce_budget(const std::string& name);

// A learned method of Table II and its shipped config.
struct ReproduceMethod {
  const char* key;     // sa_k0 | sa_k15 | si: run directories and file names
  const char* label;   // as the report and figures name it
  const char* config;  // file name in ReproduceOptions::config_dir
};
const std::vector<ReproduceMethod>& reproduce_methods();
// The scenarios every method is evaluated on.
const std::vector<std::string>& reproduce_scenarios();

// One training of the reproduction.
struct ReproduceRun {
  size_t method = 0;  // index into reproduce_methods()
  int seed = 0;
  std::string dir;  // out_dir/train/<key>_seed<seed>
  ExperimentConfig config;
};

// Every (method, seed) run in order, each config the shipped one with the budget's steps, the
// seed, the warm-ups keeping their share of the shipped run, and --envs / one thread per job.
// Throws what loading a config throws.
std::vector<ReproduceRun> plan_reproduction(const ReproduceOptions& options);

// A named scenario in the world a run was trained in: the config's simulator settings, human
// distribution and robot, and for the circle crossings its circle (goals, radius, spacing); the
// scenario keeps its own proxemics (HO or HE), and a recorded scene its people as its name says
// (a run trained with unaware humans meets `_reactive` people who all see the robot).
ScenarioSpec scenario_in_world(const std::string& name, const ExperimentConfig& config);

// One line on the world of a run (docs/calibration.md).
std::string describe_world(const ExperimentConfig& config);

// The departures of a method's config from the paper's Table I, one sentence each.
std::vector<std::string> describe_deviations(const std::string& label,
                                             const ExperimentConfig& config);

// The paths run_reproduction wrote (the report as Markdown and HTML, the replay page).
struct ReproduceOutputs {
  std::string report_md, report_html, replay_html;
  bool stopped = false;  // ReproduceOptions::stop ended the trainings: no report was written
};

// Trains (or reuses, or resumes) every run of plan_reproduction, evaluates, draws and writes the
// report into options.out_dir. One line per training and evaluation goes to `log`; a training's
// own log to its directory's train.log. Throws std::runtime_error (naming the file or run) when a
// training or evaluation fails.
ReproduceOutputs run_reproduction(const ReproduceOptions& options, std::ostream& log);

}  // namespace sinav
