// The checkpoint of a training run: one binary file (format 3) with everything
// needed to continue bit for bit — the config fingerprint, the counters, the action-noise RNG,
// the episode window, the learner's parameters and Adam state, and every env's state. Fields are
// written one by one in a fixed order (no struct padding, no maps), so two identical runs write
// identical bytes; a 64-bit FNV-1a checksum of the content ends the file and is verified on load.
// Torch-free.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rl/learner.h"
#include "sinav/rl/progress.h"

namespace sinav::rl {

struct TrainerCheckpoint {
  std::string config;  // config_fingerprint() of the run
  int64_t steps = 0, updates = 0, episodes = 0;
  uint64_t rng_state = 0;  // the action-noise and minibatch RNG
  std::vector<EpisodeWindow::Episode> window;
  LearnerState learner;
  std::string env_state;  // VecEnv::save_state()
};

std::string encode_checkpoint(const TrainerCheckpoint& checkpoint);
// Throws std::runtime_error naming `source` and what is wrong: not a sinav checkpoint, an older
// format, truncated, or a checksum mismatch (damaged).
TrainerCheckpoint decode_checkpoint(const std::string& bytes, const std::string& source);

// The checksum that ends a checkpoint: 64-bit FNV-1a of everything before it (the fuzzer uses it
// to reach the decoder behind the check).
uint64_t checkpoint_checksum(const char* data, size_t n);

}  // namespace sinav::rl
