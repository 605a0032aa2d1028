// Inference of a loaded model.pt with the fused network of src/nn (the one training acts with)
// instead of the TorchScript interpreter: the same actions to float precision, several times
// faster on scenes with many rows (docs/ppo.md, "Inference"). Private to src/rl.
#pragma once

#include <torch/script.h>

#include <memory>
#include <string>

#include "sinav/env/policy_runner.h"

namespace sinav::rl {

// A runner on the module's parameters, or nullptr when the module is not the network sinav's
// exporter writes (other parameter names or shapes, or actions that differ from its TorchScript
// forward on a probe batch by more than float rounding): such a file keeps the TorchScript runner.
std::unique_ptr<PolicyRunner> make_fused_runner(const torch::jit::Module& module,
                                                const PolicyModelInfo& info,
                                                const std::string& path);

}  // namespace sinav::rl
