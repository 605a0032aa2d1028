// The weights of a fused network as its inference forwards read them (the training rollout's,
// the evaluator's): transposed (ActorCritic::transpose_weights) for each batch size where that
// gives the bits of the weights' own layout, which the first forward of that size checks by
// running both ways. oneDNN 2.6's sgemm keeps the bits at 16 rows on its AVX-512 and AVX2 paths,
// not at 1 or 5, so the rollout's 16-env forwards take the faster layout and a policy acts the
// same either way. Torch-free.
#pragma once

#include <utility>
#include <vector>

#include "nn/actor_critic.h"

namespace sinav::nn {

class InferenceWeights {
 public:
  // `params` (the network's, kept by the caller): call again whenever they change.
  void set(const ActorCritic& net, const float* params);

  // net.forward(params, obs, mask, batch, ws, with_value), from the transposed weights where
  // they give the same bits.
  void forward(const float* obs, const float* mask, int batch, Workspace* ws, bool with_value);

 private:
  const float* transposed();  // made at the first forward that reads it after set()

  const ActorCritic* net_ = nullptr;
  const float* params_ = nullptr;
  std::vector<float> transposed_;            // of params_, or empty
  std::vector<std::pair<int, bool>> exact_;  // per batch size: whether transposed is exact
  Workspace check_;                          // the check's other forward
};

}  // namespace sinav::nn
