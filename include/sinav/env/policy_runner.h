// A trained policy as the evaluator, the CLI and Python see it: what observations it expects
// (PolicyModelInfo) and how it acts (PolicyRunner). Torch-free: the TorchScript implementation
// and the loader of model.pt files are in the rl layer (rl/policy_file.h).
#pragma once

#include <string>

#include "sinav/env/observation.h"
#include "sinav/sim/world.h"

namespace sinav {

// model.pt's attributes, each once: (kind, name in the file, member of PolicyModelInfo, in the
// content hash, lo, hi). The exporter writes them in this order, the loader reads them (ints
// range-checked against [lo, hi]), the content hash mixes the hashed ones and Python's
// PolicyRunner.info lists them: a new model field touches this list and its test. `cues` (the
// observation's options beyond the paper's rows, observation_cues) is written only when there are
// some, so a model of the paper's rows has the bytes and the hash it had before the option.
#define SINAV_POLICY_MODEL_ATTRIBUTES(X)                                 \
  X(int, history, observation.history, true, 0, 1000)                   \
  X(int, max_humans, observation.max_humans, true, 1, 4096)             \
  X(int, row_size, row_size, true, 1, 1 << 20)                          \
  X(frame, frame, observation.frame, true, 0, 0)                        \
  X(bool, normalize, observation.normalize, true, 0, 0)                 \
  X(int, lstm_hidden, lstm_hidden, true, 1, 65536)                      \
  X(string, kinematics, kinematics, true, 0, 0)                         \
  X(string, reward_model, reward_model, true, 0, 0)                     \
  X(string, sinav_version, sinav_version, false, 0, 0)                  \
  X(cues, cues, observation, true, 0, 0)

// What a saved model expects of its observations, and where it came from: written into model.pt
// by the exporter and read back by the loader — one struct for both directions.
struct PolicyModelInfo {
  ObservationConfig observation;  // history, frame, normalisation; max_humans: the training rows
  int row_size = 88;              // values per row (observation.row_size())
  int lstm_hidden = 64;
  std::string kinematics = "unicycle";               // unicycle | holonomic
  std::string reward_model = "socially_integrated";  // what it was trained with (informational)
  std::string sinav_version = "0.1.0";
};

class PolicyRunner {
 public:
  virtual ~PolicyRunner() = default;

  const PolicyModelInfo& info() const { return info_; }
  const std::string& path() const { return path_; }
  int history() const { return info_.observation.history; }
  int max_humans() const { return info_.observation.max_humans; }
  int row_size() const { return info_.row_size; }
  // Which implementation computes the actions: "fused" or "torchscript" (rl/policy_file.h).
  const std::string& inference() const { return inference_; }

  // Throws std::runtime_error saying what differs (expected vs got) when observations of this
  // config / kinematics are not what the model was trained on (history, row size, frame,
  // normalisation, kinematics).
  void check_compatible(const ObservationConfig& obs, Kinematics kinematics) const;

  // Deterministic actions (the Gaussian mean clipped to [-1, 1]^2).
  //   obs (batch, rows, row_size), mask (batch, rows), actions_out (batch, 2).
  virtual void act(const float* obs, const float* mask, int batch, int rows,
                   float* actions_out) = 0;
  void act(const float* obs, const float* mask, int batch, float* actions_out) {
    act(obs, mask, batch, max_humans(), actions_out);
  }

 protected:
  PolicyModelInfo info_;
  std::string path_;
  std::string inference_;
};

}  // namespace sinav
