// `sinav sweep PLAN.yaml`: many independent training runs (docs/sweeps.md). --list prints the
// cells, --task I runs cell I alone (for Slurm arrays, GNU parallel, Kubernetes indexed jobs),
// no --task runs every cell here --jobs J at a time, --report aggregates what has finished.
// Each cell is an ordinary `sinav train` run directory: a finished one is skipped, an
// interrupted one resumed.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "sinav/base/files.h"
#include "sinav/io/run_watch.h"
#include "sinav/io/sweep_plan.h"
#include "sinav/report/sweep_report.h"
#include "status_line.h"

#ifdef SINAV_WITH_TORCH
#include "sinav/reproduce/sweep_eval.h"
#include "sinav/rl/trainer.h"
#endif

namespace sinav::cli {
namespace {

namespace fs = std::filesystem;

// A cell whose run directory another process holds: skipped, not failed (two sweeps of one plan
// at once share the cells; the other one trains it).
constexpr int kCellInUse = 75;  // EX_TEMPFAIL

struct SweepArgs {
  std::string plan;
  bool list = false;
  std::string task;  // a cell index; text so that its error can say what is allowed
  int jobs = 0;      // 0: the machine's cores (one torch thread per run)
  bool report = false;
  bool quiet = false;
};

int64_t parse_task(const std::string& text, const SweepPlan& plan) {
  const bool digits = !text.empty() && text.size() <= 18 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  const int64_t task = digits ? std::stoll(text) : -1;
  if (task < 0 || task >= plan.num_cells()) {
    throw UsageError("--task " + text + ": expected a cell index 0 to " +
                     std::to_string(plan.num_cells() - 1) + " (the plan has " +
                     std::to_string(plan.num_cells()) + " cells)");
  }
  return task;
}

int list_cells(const SweepPlan& plan) {
  // Columns as wide as their longest entry, so that long variant names stay aligned.
  int config_width = 6, variant_width = 7;
  for (int64_t i = 0; i < plan.num_cells(); ++i) {
    const SweepCell c = plan.cell(i);
    config_width = std::max(config_width, static_cast<int>(c.config_name.size()));
    variant_width = std::max(variant_width, static_cast<int>(c.variant.size()));
  }
  std::printf("%-5s %-*s %-*s %-8s %-8s %s\n", "cell", config_width, "config", variant_width,
              "variant", "seed", "state", "run directory");
  for (int64_t i = 0; i < plan.num_cells(); ++i) {
    const SweepCell c = plan.cell(i);
    const SweepCellStatus s = sweep_cell_status(plan, c);
    std::printf("%-5lld %-*s %-*s %-8llu %-8s %s%s\n", static_cast<long long>(c.index),
                config_width, c.config_name.c_str(), variant_width, c.variant.c_str(),
                static_cast<unsigned long long>(c.seed), sweep_cell_state_name(s.state),
                c.run_dir.c_str(), s.why.empty() ? "" : ("  (" + s.why + ")").c_str());
  }
  return 0;
}

int run_task(const SweepPlan& plan, int64_t task) {
  const SweepCell cell = plan.cell(task);
  const ExperimentConfig config = sweep_cell_config(cell);  // this cell's config only
  const SweepCellStatus status = sweep_cell_status(plan, cell);
  if (status.state == SweepCellState::kDone) {
    std::cerr << "sinav sweep: cell " << task << " is done (" << cell.run_dir << "), skipped\n";
    return 0;
  }
  if (status.state == SweepCellState::kStale) {
    throw std::runtime_error("cell " + std::to_string(task) + ": " + cell.run_dir +
                             " holds a run of another config (" + status.why +
                             "); remove it to train the plan's cell, or restore the plan");
  }
#ifndef SINAV_WITH_TORCH
  (void)config;
  std::cerr << "sinav sweep: this sinav was built without libtorch (SINAV_WITH_TORCH=OFF)\n";
  return 1;
#else
  try {
    if (status.state == SweepCellState::kTrained) {
      const RunDirLock lock(cell.run_dir);
      std::cerr << "sinav sweep: cell " << task << " is trained; evaluating " << cell.run_dir
                << "/model.pt\n";
      evaluate_sweep_cell(plan, cell);
      return 0;
    }
    // An interrupted (or damaged) cell continues from its newest checkpoint; one killed before
    // its first checkpoint starts again.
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
      const RunDirLock lock(cell.run_dir);
      std::cerr << "sinav sweep: cell " << task << " trained; evaluating\n";
      evaluate_sweep_cell(plan, cell);
    }
  } catch (const OutputInUse& e) {
    std::cerr << "sinav sweep: cell " << task << " skipped: " << e.what() << "\n";
    return kCellInUse;
  }
  return 0;
#endif
}

// Starts `sinav sweep PLAN --task I` with its output appended to RUN_DIR/sweep.log (opened here,
// so a log that cannot be opened is reported with the reason). Returns the child's pid.
pid_t start_cell(const SweepArgs& args, const SweepCell& c) {
  fs::create_directories(c.run_dir);
  const std::string log = (fs::path(c.run_dir) / "sweep.log").string();
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + log + ": " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    ::dup2(fd, STDERR_FILENO);
    const std::string task = std::to_string(c.index);
    ::execl("/proc/self/exe", "sinav", "sweep", args.plan.c_str(), "--task", task.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fd);
  return pid;
}

// How a local run ends: 1 if a cell failed (each named), 0 otherwise (cells another process
// trained were skipped, not failed).
int sweep_exit_code(const std::vector<std::string>& failed, const std::vector<std::string>& in_use) {
  if (!in_use.empty()) {
    std::cerr << "sinav sweep: " << in_use.size()
              << " cell(s) were being trained by another process and were skipped\n";
  }
  if (failed.empty()) return 0;
  std::cerr << "sinav sweep: " << failed.size() << " cell(s) failed:";
  for (const std::string& f : failed) std::cerr << " " << f << ";";
  std::cerr << "\n";
  return 1;
}

// Every cell not yet done, `jobs` at a time. A cell that fails (or cannot start) is reported and
// the others go on; this returns only when every child has ended, so none outlives it. A stop
// signal is passed on to the children, which checkpoint.
int run_all(const SweepArgs& args, const SweepPlan& plan) {
  check_sweep_plan(plan);
  const int jobs = args.jobs > 0 ? args.jobs
                                 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<int64_t> todo;
  for (int64_t i = 0; i < plan.num_cells(); ++i) {
    if (sweep_cell_state(plan, plan.cell(i)) != SweepCellState::kDone) todo.push_back(i);
  }
  std::cerr << "sinav sweep: " << plan.num_cells() << " cells, " << todo.size() << " to run, "
            << jobs << " at a time\n";
  std::atomic<bool>* stop = install_stop_signals();
  StatusLine status(args.quiet, 30.0, 1.0);
  RunWatch watch;  // the running cells' progress.csv
  auto label = [](int64_t cell) { return "cell " + std::to_string(cell); };
  std::map<pid_t, int64_t> running;  // pid -> cell
  size_t next = 0;
  std::vector<std::string> failed, in_use;
  bool forwarded = false;
  while ((next < todo.size() && !stop->load()) || !running.empty()) {
    while (!stop->load() && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const SweepCell c = plan.cell(todo[next++]);
      try {
        const pid_t pid = start_cell(args, c);
        running[pid] = c.index;
        watch.add(label(c.index), c.run_dir, sweep_cell_config(c).train.total_steps);
        status.finish();
        std::cerr << "sinav sweep: cell " << c.index << " started (pid " << pid << ", log "
                  << c.run_dir << "/sweep.log)\n";
      } catch (const std::exception& e) {
        failed.push_back(std::to_string(c.index) + " (" + e.what() + ")");
        std::cerr << "sinav sweep: cell " << c.index << " not started: " << e.what() << "\n";
      }
    }
    if (running.empty()) continue;
    int wait_status = 0;
    const pid_t done = ::waitpid(-1, &wait_status, WNOHANG);
    if (done == 0) {
      // A stop signal reaches the children once (a terminal's Ctrl-C reaches them anyway; a
      // scheduler's SIGTERM may be sent to this process only); they checkpoint and exit.
      if (stop->load() && !forwarded) {
        for (const auto& [pid, cell] : running) ::kill(pid, SIGTERM);
        forwarded = true;
      }
      if (!watch.empty()) status.show("sinav sweep: " + watch.line());
      ::usleep(100000);
      continue;
    }
    if (done < 0) {
      if (errno == EINTR) continue;
      break;  // no children left
    }
    const int64_t cell = running[done];
    running.erase(done);
    watch.remove(label(cell));
    status.finish();
    const int code =
        WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
    if (code == kCellInUse) {
      in_use.push_back(std::to_string(cell));
      std::cerr << "sinav sweep: cell " << cell << " is being trained by another process; skipped\n";
    } else if (code != 0) {
      failed.push_back(std::to_string(cell) + " (exit " + std::to_string(code) + ", see " +
                       plan.cell(cell).run_dir + "/sweep.log)");
      std::cerr << "sinav sweep: cell " << cell << " stopped (exit " << code << "; see "
                << plan.cell(cell).run_dir << "/sweep.log)\n";
    } else {
      std::cerr << "sinav sweep: cell " << cell << " finished\n";
    }
  }
  restore_stop_signals();
  if (stop->load()) return stop_exit_code();
  return sweep_exit_code(failed, in_use);
}

// The report of the finished cells (src/report/sweep_report.cc), also printed.
int write_report(const SweepPlan& plan) {
  check_sweep_plan(plan);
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
  CLI::Option* task_option = sub->add_option("--task", a->task,
                  "run cell I alone (e.g. --task $SLURM_ARRAY_TASK_ID); done cells are skipped, "
                  "interrupted ones resumed");
  sub->add_option("--jobs", a->jobs, "cells at once without --task (default: the cores)")
      ->check(CLI::Range(1, 1024));
  sub->add_flag("--quiet", a->quiet, "no progress line while cells train");
  sub->add_flag("--report", a->report,
                "aggregate the finished cells into PLAN's out/report.md and report.html");
  register_command(sub, [a, task_option] {
    const bool task = task_option->count() > 0;
    if (static_cast<int>(a->list) + static_cast<int>(a->report) + (task ? 1 : 0) > 1) {
      throw UsageError("--list, --task and --report exclude each other");
    }
    const SweepPlan plan = load_sweep_plan(a->plan);
    if (a->list) {
      check_sweep_plan(plan);
      return list_cells(plan);
    }
    if (a->report) return write_report(plan);
    if (task) return run_task(plan, parse_task(a->task, plan));
    return run_all(*a, plan);
  });
}

}  // namespace sinav::cli
