// `sinav sweep PLAN.yaml`: many independent training runs (docs/sweeps.md). --list prints the
// cells, --task I runs cell I alone (for Slurm arrays, GNU parallel, Kubernetes indexed jobs),
// no --task runs every cell here --jobs J at a time, --report aggregates what has finished.
// Each cell is an ordinary `sinav train` run directory: a finished one is skipped, an
// interrupted one resumed.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "sinav/io/sweep_plan.h"
#include "sinav/sweep_report.h"

#ifdef SINAV_WITH_TORCH
#include "rl/trainer.h"
#include "sinav/sweep_eval.h"
#endif

namespace sinav::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string plan;
  bool list = false;
  int task = -1;
  int jobs = 0;  // 0: the machine's cores (one torch thread per run)
  bool report = false;
};

int list_cells(const SweepPlan& plan) {
  std::printf("%-5s %-28s %-14s %-8s %-8s %s\n", "cell", "config", "variant", "seed", "state",
              "run directory");
  for (const SweepCell& c : plan.cells) {
    std::printf("%-5d %-28s %-14s %-8llu %-8s %s\n", c.index, c.config_name.c_str(),
                c.variant.c_str(), static_cast<unsigned long long>(c.seed),
                sweep_cell_state_name(sweep_cell_state(plan, c)), c.run_dir.c_str());
  }
  return 0;
}

int run_task(const SweepPlan& plan, int task) {
  if (task < 0 || task >= static_cast<int>(plan.cells.size())) {
    throw UsageError("--task " + std::to_string(task) + ": the plan has cells 0 to " +
                     std::to_string(plan.cells.size() - 1));
  }
  const SweepCell& cell = plan.cells[task];
  const ExperimentConfig config = sweep_cell_config(cell);
  const SweepCellState state = sweep_cell_state(plan, cell);
  if (state == SweepCellState::kDone) {
    std::cerr << "sinav sweep: cell " << task << " is done (" << cell.run_dir << "), skipped\n";
    return 0;
  }
#ifndef SINAV_WITH_TORCH
  (void)config;
  std::cerr << "sinav sweep: this sinav was built without libtorch (SINAV_WITH_TORCH=OFF)\n";
  return 1;
#else
  if (state == SweepCellState::kTrained) {
    std::cerr << "sinav sweep: cell " << task << " is trained; evaluating " << cell.run_dir
              << "/model.pt\n";
    evaluate_sweep_cell(plan, cell);
    return 0;
  }
  // An interrupted cell continues from its newest checkpoint; one killed before its first
  // checkpoint starts again.
  rl::TrainOptions opt = rl::continue_or_start(cell.run_dir);
  opt.progress_bar = false;
  opt.stop = install_stop_signals();
  std::cerr << "sinav sweep: cell " << task << " (" << cell.config_name << ", " << cell.variant
            << ", seed " << cell.seed << ") -> " << cell.run_dir
            << (opt.resume ? " (resuming)" : "") << "\n";
  const rl::TrainOutcome r = rl::run_training(config, opt);
  restore_stop_signals();
  if (r.interrupted) {
    std::cerr << "sinav sweep: cell " << task << " stopped at step " << r.steps
              << "; checkpoint written, the next run of this cell resumes it\n";
    return stop_exit_code();
  }
  if (plan.eval.enabled()) {
    std::cerr << "sinav sweep: cell " << task << " trained; evaluating\n";
    evaluate_sweep_cell(plan, cell);
  }
  return 0;
#endif
}

// Every cell not yet done, `jobs` at a time, each as a child `sinav sweep PLAN --task I` (its
// output in RUN_DIR/sweep.log). A stop signal is passed on to the children, which checkpoint.
int run_all(const SweepArgs& args, const SweepPlan& plan) {
  const int jobs = args.jobs > 0 ? args.jobs
                                 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<int> todo;
  for (const SweepCell& c : plan.cells) {
    if (sweep_cell_state(plan, c) != SweepCellState::kDone) todo.push_back(c.index);
  }
  std::cerr << "sinav sweep: " << plan.cells.size() << " cells, " << todo.size() << " to run, "
            << jobs << " at a time\n";
  std::atomic<bool>* stop = install_stop_signals();
  std::map<pid_t, int> running;  // pid -> cell
  size_t next = 0;
  int failed = 0;
  bool forwarded = false;
  while ((next < todo.size() && !stop->load()) || !running.empty()) {
    while (!stop->load() && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const SweepCell& c = plan.cells[todo[next++]];
      fs::create_directories(c.run_dir);
      const std::string log = (fs::path(c.run_dir) / "sweep.log").string();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("sinav sweep: fork failed");
      if (pid == 0) {
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        std::FILE* f = std::freopen(log.c_str(), "a", stderr);
        if (f == nullptr) ::_exit(1);
        const std::string task = std::to_string(c.index);
        ::execl("/proc/self/exe", "sinav", "sweep", args.plan.c_str(), "--task", task.c_str(),
                static_cast<char*>(nullptr));
        ::_exit(127);
      }
      running[pid] = c.index;
      std::cerr << "sinav sweep: cell " << c.index << " started (pid " << pid << ", log " << log
                << ")\n";
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done == 0) {
      // A stop signal reaches the children once (a terminal's Ctrl-C reaches them anyway; a
      // scheduler's SIGTERM may be sent to this process only); they checkpoint and exit.
      if (stop->load() && !forwarded) {
        for (const auto& [pid, cell] : running) ::kill(pid, SIGTERM);
        forwarded = true;
      }
      ::usleep(100000);
      continue;
    }
    if (done < 0) break;
    const int cell = running[done];
    running.erase(done);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != 0) ++failed;
    std::cerr << "sinav sweep: cell " << cell << " " << (code == 0 ? "finished" : "stopped")
              << (code == 0 ? "" : " (exit " + std::to_string(code) + ")") << "\n";
  }
  restore_stop_signals();
  if (stop->load()) return stop_exit_code();
  return failed == 0 ? 0 : 1;
}

// The report of the finished cells (src/report/sweep_report.cc), also printed.
int write_report(const SweepPlan& plan) {
  std::vector<SweepBaseline> baselines;
#ifdef SINAV_WITH_TORCH
  baselines = evaluate_sweep_baselines(plan);
#endif
  const ReportPage page = write_sweep_report(plan, baselines);
  std::cout << page_markdown(page);
  std::cerr << "sinav sweep: wrote " << plan.out << "/report.md, report.html\n";
  return 0;
}

}  // namespace

void add_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Run a plan of many training runs (configs x variants x seeds; docs/sweeps.md)");
  sub->add_option("PLAN", a->plan, "sweep plan (YAML), e.g. configs/sweeps/rv_ablation.yaml")
      ->required();
  sub->add_flag("--list", a->list, "print the cells: index, config, variant, seed, state, run dir");
  sub->add_option("--task", a->task,
                  "run cell I alone (e.g. --task $SLURM_ARRAY_TASK_ID); done cells are skipped, "
                  "interrupted ones resumed")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--jobs", a->jobs, "cells at once without --task (default: the cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("--report", a->report,
                "aggregate the finished cells into PLAN's out/report.md and report.html");
  register_command(sub, [a] {
    if (static_cast<int>(a->list) + static_cast<int>(a->report) + (a->task >= 0 ? 1 : 0) > 1) {
      throw UsageError("--list, --task and --report exclude each other");
    }
    const SweepPlan plan = load_sweep_plan(a->plan);
    if (a->list) return list_cells(plan);
    if (a->report) return write_report(plan);
    if (a->task >= 0) return run_task(plan, a->task);
    return run_all(*a, plan);
  });
}

}  // namespace sinav::cli
