// A trained policy loaded from a TorchScript file written by `sinav train` (DIR/model.pt), for the
// evaluator, the CLI and Python. Torch-free interface; implemented in src/rl with torch::jit
// (available when sinav is built with SINAV_WITH_TORCH).
#pragma once

#include <memory>
#include <string>

#include "sinav/observation.h"
#include "sinav/world.h"

namespace sinav {

// What a saved model expects of its observations, and where it came from: written into model.pt
// as attributes by the exporter (src/rl/policy.cc) and read back by PolicyRunner::load — one
// struct for both directions.
struct PolicyModelInfo {
  int history = 15;     // observation history k the model was trained with
  int max_humans = 7;   // rows per observation in training (the LSTM accepts any number)
  int row_size = 88;    // values per row (ObservationConfig::row_size of `history`)
  int lstm_hidden = 64;
  ObservationFrame frame = ObservationFrame::kWorld;  // observation.frame
  bool normalize = false;  // observation.normalize
  std::string kinematics = "unicycle";              // unicycle | holonomic
  std::string reward_model = "socially_integrated";  // what it was trained with (informational)
  std::string sinav_version = "0.1.0";

  // The observation config the model was trained on (max_humans: the training rows).
  ObservationConfig observation() const {
    ObservationConfig o;
    o.history = history;
    o.max_humans = max_humans;
    o.frame = frame;
    o.normalize = normalize;
    return o;
  }
};

class PolicyRunner {
 public:
  // Throws std::runtime_error naming the file if it is missing, corrupt or not a sinav policy.
  static std::unique_ptr<PolicyRunner> load(const std::string& path);
  virtual ~PolicyRunner() = default;

  const PolicyModelInfo& info() const { return info_; }
  int history() const { return info_.history; }
  int max_humans() const { return info_.max_humans; }
  int row_size() const { return info_.row_size; }

  // Throws std::runtime_error saying what differs (expected vs got) when observations of this
  // config / kinematics are not what the model was trained on (history, row size, kinematics).
  void check_compatible(const ObservationConfig& obs, Kinematics kinematics) const;

  // Deterministic actions (the Gaussian mean clipped to [-1, 1]^2).
  //   obs (batch, rows, row_size), mask (batch, rows), actions_out (batch, 2).
  virtual void act(const float* obs, const float* mask, int batch, int rows,
                   float* actions_out) = 0;
  void act(const float* obs, const float* mask, int batch, float* actions_out) {
    act(obs, mask, batch, info_.max_humans, actions_out);
  }

 protected:
  PolicyModelInfo info_;
  std::string path_;
};

}  // namespace sinav
