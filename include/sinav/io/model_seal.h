// model.pt's seal: a 64-bit FNV-1a hash of the whole file, kept in its zip archive's comment
// (the last bytes of a zip file, which zip readers, libtorch and Python's torch.jit.load
// included, skip). Checked on load before libtorch parses a byte, so a damaged file is refused by
// name instead of being run with other code or crashing the parser. Torch-free.
#pragma once

#include <string>

namespace sinav {

// The zip archive `zip` (ending in an end-of-central-directory record without a comment, as
// libtorch writes it) with the seal as its comment. Throws std::invalid_argument for anything
// else.
std::string seal_model_file(std::string zip);

enum class ModelSeal {
  kSealed,    // the seal is there and matches
  kUnsealed,  // a zip archive without a comment: a model written before the seal existed
};

// Checks `bytes` (a whole model file). Throws std::runtime_error naming `name` and what is wrong
// when the file is not a zip archive or its seal does not match its bytes.
ModelSeal check_model_seal(const std::string& bytes, const std::string& name);

}  // namespace sinav
