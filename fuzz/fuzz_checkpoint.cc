// libFuzzer target: the checkpoint decoder and the vector env's saved state inside it. The
// fuzzer's bytes get a valid checksum appended (a damaged file is rejected by the checksum before
// anything else; this reaches the decoding behind it), then a decoded env state is loaded into a
// VecEnv of the default config.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rl/checkpoint.h"
#include "sinav/config/experiment_config.h"
#include "sinav/env/vec_env.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const uint64_t sum = sinav::rl::checkpoint_checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  sinav::rl::TrainerCheckpoint c;
  try {
    c = sinav::rl::decode_checkpoint(bytes, "fuzz.bin");
  } catch (const std::runtime_error&) {
    return 0;
  }
  static const sinav::ExperimentConfig config = [] {
    sinav::ExperimentConfig e;
    e.env.observation.history = 1;
    return e;
  }();
  sinav::VecEnv venv(config.env, 2, 0, 1);
  try {
    venv.load_state(c.env_state);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
