// Loading a trained policy from a model.pt file written by `sinav train` (TorchScript, sealed:
// io/model_seal.h). Implemented with libtorch (a build with SINAV_WITH_TORCH).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sinav/base/name_table.h"
#include "sinav/env/policy_runner.h"

namespace sinav {

// How a loaded model computes its actions. kFused: the fused network of src/nn, the one that
// acted during training (several times faster on scenes with many rows; a file whose script is
// not the exporter's network falls back to TorchScript). kTorchScript: libtorch's interpreter of
// the file's own script, the reference. Actions agree to ~1e-6 (docs/ppo.md, "Inference").
enum class PolicyInference { kFused, kTorchScript };
// Inline: the CLI names the choice in a build without libtorch too.
inline const NameTable<PolicyInference>& policy_inference_names() {
  static const NameTable<PolicyInference> names("policy inference", {"fused", "torchscript"});
  return names;
}

// Throws std::runtime_error naming the file if it is missing, a directory, damaged (its seal),
// not a sinav policy, or its attributes are out of range or contradict each other.
std::unique_ptr<PolicyRunner> load_policy_runner(
    const std::string& path, PolicyInference inference = PolicyInference::kFused);

}  // namespace sinav
