// The run directory of `sinav train` (trainer.h): config.yaml, progress.csv, checkpoints/,
// model.pt, summary.json.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "rl/config_text.h"
#include "rl/files.h"
#include "rl/torch_setup.h"
#include "rl/trainer.h"
#include "sinav/io/progress_csv.h"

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

TrainOutcome run_training(const ExperimentConfig& config, const TrainOptions& opt) {
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  const fs::path out(opt.out_dir);
  const fs::path ckdir = out / "checkpoints";
  const fs::path csv = out / "progress.csv";
  const RunDirLock lock(opt.out_dir);  // held until this function returns
  const bool has_run = fs::exists(csv) || fs::exists(ckdir) || fs::exists(out / "model.pt");
  if (has_run && !opt.resume && !opt.force) {
    throw std::runtime_error(opt.out_dir +
                             " holds another run (progress.csv, checkpoints/ or model.pt); use "
                             "--resume to continue it or --force to overwrite it");
  }
  if (opt.force && !opt.resume) {
    for (const char* f : {"progress.csv", "model.pt", "summary.json", "config.yaml"}) {
      fs::remove(out / f);
    }
    fs::remove_all(ckdir);
  }
  fs::create_directories(ckdir);

  configure_torch_threads(1);
  const BlasInfo blas = detect_blas();
  log << "sinav train: " << blas.describe() << "\n";
  if (blas.reference) {
    log << "WARNING: libtorch is using the REFERENCE BLAS, about 7x slower than OpenBLAS.\n"
        << "WARNING: install libopenblas0-pthread (update-alternatives --config "
           "libblas.so.3-x86_64-linux-gnu) for full speed.\n";
  }

  Trainer trainer(config);
  std::string last_ckpt;
  if (opt.resume) {
    // The newest checkpoint that loads; a damaged newer one is reported and skipped.
    const std::vector<std::string> candidates = checkpoints_newest_first(ckdir.string());
    if (candidates.empty()) {
      throw std::runtime_error("--resume: no checkpoint in " + ckdir.string());
    }
    std::string errors;
    for (const std::string& path : candidates) {
      try {
        trainer.load_checkpoint(path);
        last_ckpt = path;
        break;
      } catch (const std::runtime_error& e) {
        // Another configuration is not damage: the older checkpoints have the same one.
        if (std::string(e.what()).find("another configuration") != std::string::npos) throw;
        log << "sinav train: " << e.what() << "; trying an older checkpoint\n";
        errors += std::string("\n  ") + e.what();
      }
    }
    if (last_ckpt.empty()) {
      throw std::runtime_error("--resume: no checkpoint in " + ckdir.string() + " loads:" + errors);
    }
    truncate_progress_csv(csv.string(), trainer.steps());
    log << "sinav train: resumed from " << last_ckpt << " at step " << trainer.steps() << "\n";
  } else {
    write_file_atomic(csv.string(), std::string(kProgressColumns) + "\n");
  }
  write_file_atomic((out / "config.yaml").string(), config_to_yaml(config));

  const int64_t total = config.train.total_steps;
  const int64_t start_step = trainer.steps();
  int64_t last_ckpt_step = trainer.steps();
  const auto t0 = Clock::now();
  auto last_log = t0;
  TrainOutcome outcome;
  int local_updates = 0;
  // Early stop (train.converge_*): the streak of updates at or above the threshold, rebuilt from
  // progress.csv on resume so that a resumed run stops where an uninterrupted one would.
  const double converge = config.train.converge_success_rate;
  int streak = 0;
  if (converge > 0.0) {
    for (double s : read_progress_csv(csv.string()).success_rate) {
      streak = s >= converge ? streak + 1 : 0;
    }
  }
  while (trainer.steps() < total && !(converge > 0.0 && streak >= config.train.converge_updates)) {
    ProgressRow row;
    try {
      row = trainer.iterate();
    } catch (const TrainingDiverged& e) {
      throw TrainingDiverged(std::string(e.what()) + "; stopped. The last good checkpoint is " +
                             (last_ckpt.empty() ? std::string("(none)") : last_ckpt));
    }
    outcome.last = row;
    ++local_updates;
    streak = converge > 0.0 && row.success_rate >= converge ? streak + 1 : 0;
    append_line(csv.string(), format_progress_row(row));
    const double elapsed = seconds_since(t0);
    if (opt.progress_bar) {
      log << "\r" << progress_bar_line(row, total, elapsed, start_step) << "\x1b[K" << std::flush;
    } else if (seconds_since(last_log) >= 10.0 || trainer.steps() >= total) {
      last_log = Clock::now();
      char buf[256];
      std::snprintf(buf, sizeof(buf),
                    "step %lld/%lld  %.0f steps/s  episodes %lld  success %.2f  collision %.2f  "
                    "timeout %.2f  return %.2f",
                    static_cast<long long>(row.step), static_cast<long long>(total),
                    (row.step - start_step) / std::max(elapsed, 1e-9),
                    static_cast<long long>(row.episodes), row.success_rate, row.collision_rate,
                    row.timeout_rate, row.ep_return_mean);
      log << buf << "\n" << std::flush;
    }
    if (opt.stop_after_updates >= 0 && local_updates >= opt.stop_after_updates) {
      outcome.killed = true;
      break;
    }
    const bool stop = opt.stop && opt.stop->load();
    const bool converged = converge > 0.0 && streak >= config.train.converge_updates;
    if (stop || trainer.steps() - last_ckpt_step >= config.train.checkpoint_every ||
        trainer.steps() >= total || converged) {
      last_ckpt = checkpoint_name(ckdir.string(), trainer.steps());
      trainer.save_checkpoint(last_ckpt);
      prune_checkpoints(ckdir.string());
      last_ckpt_step = trainer.steps();
    }
    if (stop) {
      outcome.interrupted = true;
      break;
    }
  }
  if (opt.progress_bar) log << "\n";
  outcome.steps = trainer.steps();
  outcome.updates = trainer.updates();
  outcome.wall_seconds = seconds_since(t0);
  if (outcome.killed || outcome.interrupted) return outcome;

  if (last_ckpt_step != trainer.steps()) {  // e.g. total_steps already reached on resume
    last_ckpt = checkpoint_name(ckdir.string(), trainer.steps());
    trainer.save_checkpoint(last_ckpt);
    prune_checkpoints(ckdir.string());
  }
  outcome.model_path = (out / "model.pt").string();
  trainer.export_model(outcome.model_path);
  const ProgressRow& r = outcome.last;
  nlohmann::json j = {
      {"steps", outcome.steps},
      {"updates", outcome.updates},
      {"episodes", r.episodes},
      {"wall_seconds_this_process", outcome.wall_seconds},
      {"steps_per_second", (outcome.steps - start_step) / std::max(outcome.wall_seconds, 1e-9)},
      {"success_rate", r.success_rate},
      {"collision_rate", r.collision_rate},
      {"timeout_rate", r.timeout_rate},
      {"ep_return_mean", r.ep_return_mean},
      {"ep_length_mean", r.ep_length_mean},
      {"window_episodes", 100},
      {"seed", config.train.seed},
      {"num_envs", config.train.num_envs},
      {"threads", config.train.threads},
      {"blas", blas.library},
      {"model", "model.pt"},
      {"checkpoint", fs::path(last_ckpt).filename().string()},
      {"converged", converge > 0.0 && streak >= config.train.converge_updates}};
  write_file_atomic((out / "summary.json").string(), j.dump(2) + "\n");
  return outcome;
}

}  // namespace sinav::rl
