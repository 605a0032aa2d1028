// Loading a trained policy from a model.pt file written by `sinav train` (TorchScript, sealed:
// io/model_seal.h). Implemented with libtorch (a build with SINAV_WITH_TORCH).
#pragma once

#include <memory>
#include <string>

#include "sinav/env/policy_runner.h"

namespace sinav {

// Throws std::runtime_error naming the file if it is missing, a directory, damaged (its seal),
// not a sinav policy, or its attributes are out of range or contradict each other.
std::unique_ptr<PolicyRunner> load_policy_runner(const std::string& path);

}  // namespace sinav
