#include "nn/inference_weights.h"

#include <cstring>

namespace sinav::nn {
namespace {

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

void InferenceWeights::set(const ActorCritic& net, const float* params) {
  if (net_ != &net) exact_.clear();  // the verdicts are the shapes'
  net_ = &net;
  params_ = params;
  transposed_.clear();
}

void InferenceWeights::forward(const float* obs, const float* mask, int batch, Workspace* ws,
                               bool with_value) {
  const ActorCritic& net = *net_;
  if (!net.transposing_pays()) {
    net.forward(params_, obs, mask, batch, ws, with_value);
    return;
  }
  for (const auto& [size, exact] : exact_) {
    if (size != batch) continue;
    net.forward(params_, obs, mask, batch, ws, with_value, exact ? transposed() : nullptr);
    return;
  }
  // The check runs the value head too, whatever with_value says: a batch size's verdict then
  // holds for forwards with and without it.
  net.forward(params_, obs, mask, batch, ws, /*with_value=*/true);
  net.forward(params_, obs, mask, batch, &check_, /*with_value=*/true, transposed());
  const bool exact = same_bits(ws->mean, check_.mean) && same_bits(ws->h, check_.h) &&
                     same_bits(ws->value, check_.value);
  exact_.emplace_back(batch, exact);
}

const float* InferenceWeights::transposed() {
  if (transposed_.empty()) {
    transposed_.resize(net_->num_params());
    net_->transpose_weights(params_, transposed_.data());
  }
  return transposed_.data();
}

}  // namespace sinav::nn
