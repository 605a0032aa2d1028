// libFuzzer target: model.pt's seal (io/model_seal.h), the check that runs on a model file's
// bytes before libtorch parses them. Any input is sealed, unsealed or refused with a
// std::runtime_error; a sealed input stays sealed only unchanged, and sealing an unsealed
// archive gives a file the check accepts.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sinav/io/model_seal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    if (sinav::check_model_seal(bytes, "fuzz.pt") == sinav::ModelSeal::kUnsealed) {
      const std::string sealed = sinav::seal_model_file(bytes);
      if (sinav::check_model_seal(sealed, "fuzz.pt") != sinav::ModelSeal::kSealed) {
        __builtin_trap();
      }
      std::string flipped = sealed;
      flipped[size % flipped.size()] ^= 1;
      bool refused = false;
      try {
        sinav::check_model_seal(flipped, "fuzz.pt");
      } catch (const std::runtime_error&) {
        refused = true;
      }
      if (!refused) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
