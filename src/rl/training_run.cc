// The run directory of `sinav train` (trainer.h; its files: io/run_dir.h). run_training reads as
// its stages: prepare the directory, start or resume, train until done, finish (model, summary).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "rl/config_text.h"
#include "sinav/base/files.h"
#include "sinav/io/progress_csv.h"
#include "sinav/io/run_dir.h"
#include "sinav/rl/torch_setup.h"
#include "sinav/rl/trainer.h"

namespace sinav::rl {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::vector<std::string> checkpoints_newest_first(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ckpt_", 0) == 0 && name.size() > 4 &&
        name.compare(name.size() - 4, 4, ".bin") == 0) {
      found.push_back(e.path().string());
    }
  }
  std::sort(found.rbegin(), found.rend());  // the step is zero-padded: names sort by step
  return found;
}

std::string latest_checkpoint(const std::string& dir) {
  const std::vector<std::string> all = checkpoints_newest_first(dir);
  return all.empty() ? std::string() : all.front();
}

TrainOptions continue_or_start(const std::string& out_dir) {
  TrainOptions opt;
  opt.out_dir = out_dir;
  opt.resume = !latest_checkpoint(out_dir + "/checkpoints").empty();
  opt.force = !opt.resume;
  return opt;
}

namespace {

std::string checkpoint_name(const std::string& dir, int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "ckpt_%012lld.bin", static_cast<long long>(step));
  return (fs::path(dir) / buf).string();
}

// Keeps the newest two checkpoints.
void prune_checkpoints(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("ckpt_", 0) == 0) names.push_back(e.path().string());
  }
  std::sort(names.begin(), names.end());
  for (size_t i = 0; i + 2 < names.size(); ++i) fs::remove(names[i]);
}

}  // namespace

namespace {

// A run directory may hold one run: refused unless resumed or forced; forced, it is cleared.
void prepare_run_dir(const RunDir& run, const TrainOptions& opt) {
  const bool has_run = fs::exists(run.progress_csv()) || fs::exists(run.checkpoints()) ||
                       fs::exists(run.model());
  if (has_run && !opt.resume && !opt.force) {
    throw std::runtime_error(run.dir +
                             " holds another run (progress.csv, checkpoints/ or model.pt); use "
                             "--resume to continue it or --force to overwrite it");
  }
  if (opt.force && !opt.resume) {
    for (const std::string& f : {run.progress_csv(), run.model(), run.summary(), run.config()}) {
      fs::remove(f);
    }
    fs::remove_all(run.checkpoints());
  }
  fs::create_directories(run.checkpoints());
}

// Loads the newest checkpoint that loads (a damaged newer one is reported and skipped) and cuts
// progress.csv back to it; returns its path.
std::string resume_from_checkpoint(Trainer& trainer, const ExperimentConfig& config,
                                   const RunDir& run, std::ostream& log) {
  const std::vector<std::string> candidates = checkpoints_newest_first(run.checkpoints());
  if (candidates.empty()) throw std::runtime_error("--resume: no checkpoint in " + run.checkpoints());
  if (!fs::exists(run.progress_csv())) {
    throw std::runtime_error("--resume: " + run.progress_csv() +
                             " is missing, so the run's training curve would restart in the "
                             "middle; restore it, or start again with --force");
  }
  std::string errors;
  for (const std::string& path : candidates) {
    try {
      trainer.load_checkpoint(path);
      if (trainer.steps() > config.train.total_steps) {
        log << "sinav train: the run in " << run.dir << " has " << trainer.steps()
            << " steps already, more than --steps / train.total_steps "
            << config.train.total_steps << "; it ends here, at step " << trainer.steps() << "\n";
      }
      truncate_progress_csv(run.progress_csv(), trainer.steps());
      log << "sinav train: resumed from " << path << " at step " << trainer.steps() << "\n";
      return path;
    } catch (const std::runtime_error& e) {
      // Another configuration is not damage: the older checkpoints have the same one.
      if (std::string(e.what()).find("another configuration") != std::string::npos) throw;
      log << "sinav train: " << e.what() << "; trying an older checkpoint\n";
      errors += std::string("\n  ") + e.what();
    }
  }
  throw std::runtime_error("--resume: no checkpoint in " + run.checkpoints() + " loads:" + errors);
}

// The early stop's streak of updates at or above train.converge_success_rate, rebuilt from
// progress.csv so that a resumed run stops where an uninterrupted one would.
int convergence_streak(const ExperimentConfig& config, const RunDir& run) {
  int streak = 0;
  const double converge = config.train.converge_success_rate;
  if (converge <= 0.0) return 0;
  for (double s : read_progress_csv(run.progress_csv()).success_rate) {
    streak = s >= converge ? streak + 1 : 0;
  }
  return streak;
}

bool converged(const ExperimentConfig& config, int streak) {
  return config.train.converge_success_rate > 0.0 && streak >= config.train.converge_updates;
}

std::string progress_log_line(const ProgressRow& row, int64_t total, int64_t start_step,
                              double elapsed) {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "step %lld/%lld  %.0f steps/s  episodes %lld  success %.2f  collision %.2f  "
                "timeout %.2f  return %.2f",
                static_cast<long long>(row.step), static_cast<long long>(total),
                (row.step - start_step) / std::max(elapsed, 1e-9),
                static_cast<long long>(row.episodes), row.success_rate, row.collision_rate,
                row.timeout_rate, row.ep_return_mean);
  return buf;
}

// The last row of progress.csv as far as a summary needs it (a run finished in an earlier
// process: its statistics are those of its last update).
ProgressRow last_progress_row(const RunDir& run) {
  ProgressRow r;
  const ProgressColumns c = read_progress_csv(run.progress_csv());
  if (c.rows() == 0) return r;
  auto last = [](const std::vector<double>& v) { return v.empty() ? 0.0 : v.back(); };
  r.step = static_cast<int64_t>(last(c.step));
  r.episodes = static_cast<int64_t>(last(c.episodes));
  r.success_rate = last(c.success_rate);
  r.collision_rate = last(c.collision_rate);
  r.timeout_rate = last(c.timeout_rate);
  r.ep_return_mean = last(c.ep_return_mean);
  r.ep_length_mean = last(c.ep_length_mean);
  return r;
}

// A run whose model and summary are there, intact, and say what the run now is (a resume of a
// finished run, whose summary must not be rewritten with this process's empty statistics).
bool finished_intact(const RunDir& run, int64_t steps, bool is_converged) {
  if (!fs::exists(run.model())) return false;
  try {
    const RunSummary s = read_run_summary(run.summary());
    return s.steps == steps && s.converged == is_converged;
  } catch (const std::runtime_error&) {
    return false;
  }
}

}  // namespace

namespace {

void log_blas(std::ostream& log, const BlasInfo& blas) {
  log << "sinav train: " << blas.describe() << "\n";
  if (blas.reference) {
    log << "WARNING: libtorch is using the REFERENCE BLAS, about 7x slower than OpenBLAS.\n"
        << "WARNING: install libopenblas0-pthread (update-alternatives --config "
           "libblas.so.3-x86_64-linux-gnu) for full speed.\n";
  }
}

// Where a run stands while it trains.
struct RunState {
  std::string last_ckpt;       // the newest checkpoint written or resumed from
  int64_t last_ckpt_step = 0;  // its step
  int64_t start_step = 0;      // where this process started
  int streak = 0;              // updates in a row at or above the early stop's threshold
};

// Trains until total_steps, the early stop, a stop signal or the test hook; a checkpoint every
// checkpoint_every steps, at the end and at a stop.
void train_until_done(Trainer& trainer, const ExperimentConfig& config, const RunDir& run,
                      const TrainOptions& opt, std::ostream& log, RunState* st,
                      TrainOutcome* outcome) {
  const int64_t total = config.train.total_steps;
  const auto t0 = Clock::now();
  auto last_log = t0;
  int local_updates = 0;
  while (trainer.steps() < total && !converged(config, st->streak)) {
    ProgressRow row;
    try {
      row = trainer.iterate();
    } catch (const TrainingDiverged& e) {
      throw TrainingDiverged(std::string(e.what()) + "; stopped. The last good checkpoint is " +
                             (st->last_ckpt.empty() ? std::string("(none)") : st->last_ckpt));
    }
    outcome->last = row;
    ++local_updates;
    st->streak = config.train.converge_success_rate > 0.0 &&
                         row.success_rate >= config.train.converge_success_rate
                     ? st->streak + 1
                     : 0;
    append_line(run.progress_csv(), format_progress_row(row));
    const double elapsed = seconds_since(t0);
    if (opt.quiet) {
      // nothing per update
    } else if (opt.progress_bar) {
      log << "\r" << progress_bar_line(row, total, elapsed, st->start_step) << "\x1b[K"
          << std::flush;
    } else if (seconds_since(last_log) >= 10.0 || trainer.steps() >= total) {
      last_log = Clock::now();
      log << progress_log_line(row, total, st->start_step, elapsed) << "\n" << std::flush;
    }
    if (opt.stop_after_updates >= 0 && local_updates >= opt.stop_after_updates) {
      outcome->killed = true;
      break;
    }
    const bool stop = opt.stop && opt.stop->load();
    if (stop || trainer.steps() - st->last_ckpt_step >= config.train.checkpoint_every ||
        trainer.steps() >= total || converged(config, st->streak)) {
      st->last_ckpt = checkpoint_name(run.checkpoints(), trainer.steps());
      trainer.save_checkpoint(st->last_ckpt);
      prune_checkpoints(run.checkpoints());
      st->last_ckpt_step = trainer.steps();
    }
    if (stop) {
      outcome->interrupted = true;
      break;
    }
  }
  if (opt.progress_bar && !opt.quiet) log << "\n";
  outcome->steps = trainer.steps();
  outcome->updates = trainer.updates();
  outcome->wall_seconds = seconds_since(t0);
}

// The last checkpoint, the model, then the summary (its presence means "finished").
void finish_run(const Trainer& trainer, const ExperimentConfig& config, const RunDir& run,
                const BlasInfo& blas, RunState* st, TrainOutcome* outcome) {
  if (st->last_ckpt_step != trainer.steps() || st->last_ckpt.empty()) {
    st->last_ckpt = checkpoint_name(run.checkpoints(), trainer.steps());
    trainer.save_checkpoint(st->last_ckpt);
    prune_checkpoints(run.checkpoints());
  }
  outcome->model_path = run.model();
  trainer.export_model(outcome->model_path);
  const ProgressRow& r = outcome->last;
  RunSummary s;
  s.steps = outcome->steps;
  s.updates = outcome->updates;
  s.episodes = r.episodes;
  s.wall_seconds_this_process = outcome->wall_seconds;
  s.steps_per_second =
      (outcome->steps - st->start_step) / std::max(outcome->wall_seconds, 1e-9);
  s.success_rate = r.success_rate;
  s.collision_rate = r.collision_rate;
  s.timeout_rate = r.timeout_rate;
  s.ep_return_mean = r.ep_return_mean;
  s.ep_length_mean = r.ep_length_mean;
  s.window_episodes = 100;
  s.seed = config.train.seed;
  s.num_envs = config.train.num_envs;
  s.threads = config.train.threads;
  s.blas = blas.library;
  s.model = fs::path(run.model()).filename().string();
  s.checkpoint = fs::path(st->last_ckpt).filename().string();
  s.converged = converged(config, st->streak);
  write_file_atomic(run.summary(), run_summary_json(s));
}

}  // namespace

TrainOutcome run_training(const ExperimentConfig& config, const TrainOptions& opt) {
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  const RunDir run{opt.out_dir};
  const RunDirLock lock(opt.out_dir);  // held until this function returns
  prepare_run_dir(run, opt);
  configure_torch_threads(1);
  const BlasInfo blas = detect_blas();
  log_blas(log, blas);

  // Start or resume.
  Trainer trainer(config);
  RunState st;
  if (opt.resume) {
    st.last_ckpt = resume_from_checkpoint(trainer, config, run, log);
  } else {
    write_file_atomic(run.progress_csv(), std::string(kProgressColumns) + "\n");
  }
  st.start_step = st.last_ckpt_step = trainer.steps();
  st.streak = convergence_streak(config, run);
  TrainOutcome outcome;
  outcome.last = last_progress_row(run);
  const bool done = st.start_step >= config.train.total_steps || converged(config, st.streak);
  if (opt.resume && done && finished_intact(run, st.start_step, converged(config, st.streak))) {
    // Nothing to do: the summary of the run that finished stays as it was.
    log << "sinav train: " << run.dir << " finished at step " << st.start_step
        << " already; nothing to do\n";
    outcome.steps = st.start_step;
    outcome.updates = trainer.updates();
    outcome.model_path = run.model();
    return outcome;
  }
  write_file_atomic(run.config(), config_to_yaml(config));

  train_until_done(trainer, config, run, opt, log, &st, &outcome);
  if (outcome.killed || outcome.interrupted) return outcome;
  finish_run(trainer, config, run, blas, &st, &outcome);
  return outcome;
}

}  // namespace sinav::rl
