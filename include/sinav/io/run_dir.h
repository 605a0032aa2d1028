// The contract of a training run directory (`sinav train --out DIR`): the names of its files and
// the typed summary.json, in one place for the trainer, `sinav reproduce`, `sinav sweep` and the
// reports. Torch-free.
//
//   DIR/progress.csv   one row per PPO update (io/progress_csv.h)
//   DIR/config.yaml    the fully resolved config of the run
//   DIR/checkpoints/   ckpt_STEP.bin, the newest few
//   DIR/model.pt       the TorchScript policy, sealed (io/model_seal.h)
//   DIR/summary.json   written last: the run finished (RunSummary)
//   DIR/eval.json      a sweep cell's evaluation (sweep_eval.h)
#pragma once

#include <cstdint>
#include <string>

namespace sinav {

struct RunDir {
  std::string dir;
  std::string progress_csv() const { return dir + "/progress.csv"; }
  std::string config() const { return dir + "/config.yaml"; }
  std::string checkpoints() const { return dir + "/checkpoints"; }
  std::string model() const { return dir + "/model.pt"; }
  std::string summary() const { return dir + "/summary.json"; }
  std::string eval() const { return dir + "/eval.json"; }
  std::string adaptation() const { return dir + "/adaptation.json"; }  // a sweep's benchmark
};

// summary.json's members, each once: (type, name). The JSON writer and the strict reader are made
// from this list, so a new member touches this line and its test.
#define SINAV_RUN_SUMMARY_MEMBERS(X)                                                 \
  X(int64_t, steps)                                                                  \
  X(int64_t, updates)                                                                \
  X(int64_t, episodes)                                                               \
  X(double, wall_seconds_this_process)                                               \
  X(double, steps_per_second)                                                        \
  X(double, success_rate)                                                            \
  X(double, collision_rate)                                                          \
  X(double, timeout_rate)                                                            \
  X(double, ep_return_mean)                                                          \
  X(double, ep_length_mean)                                                          \
  X(int64_t, window_episodes)                                                        \
  X(uint64_t, seed)                                                                  \
  X(int64_t, num_envs)                                                               \
  X(int64_t, threads)                                                                \
  X(std::string, blas)                                                               \
  X(std::string, model)                                                              \
  X(std::string, checkpoint)                                                         \
  X(bool, converged)

// What a finished run reports (the rates and means over the last `window_episodes` training
// episodes).
struct RunSummary {
#define SINAV_MEMBER(type, name) type name{};
  SINAV_RUN_SUMMARY_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
};

std::string run_summary_json(const RunSummary& summary);
// Throws std::runtime_error naming `path` when the file is missing, not JSON, or lacks a member
// or has one of another type: a damaged summary is never read as zeros.
RunSummary read_run_summary(const std::string& path);
RunSummary parse_run_summary(const std::string& text, const std::string& source);

}  // namespace sinav
