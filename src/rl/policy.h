// The paper's actor-critic (SPEC §7): a shared LSTM over the human rows (farthest first, closest
// last; padding rows at the front, masked out), its last hidden state concatenated with the robot
// part o_0, then separate policy and value MLPs and a diagonal Gaussian with a learned,
// state-independent log standard deviation. Private to src/rl (includes libtorch).
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "sinav/config/experiment_config.h"
#include "sinav/env/policy_runner.h"

namespace sinav::rl {

struct PolicyOutput {
  torch::Tensor mean;   // (B, 2), Gaussian mean in the normalised action box (unclipped)
  torch::Tensor value;  // (B)
};

struct ActionEvaluation {
  torch::Tensor log_prob;  // (B)
  torch::Tensor entropy;   // (B)
  torch::Tensor value;     // (B)
};

class ActorCriticImpl : public torch::nn::Module {
 public:
  // row_size: values per observation row (the LSTM input is the whole row [o_0, o_i]).
  ActorCriticImpl(const PolicyConfig& config, int row_size);

  // obs (B, rows, row_size), mask (B, rows). all_rows_real: the caller knows the mask is all ones,
  // so the fused torch::nn::LSTM may be used; otherwise the masked LSTM runs step by step.
  PolicyOutput forward(const torch::Tensor& obs, const torch::Tensor& mask, bool all_rows_real);
  ActionEvaluation evaluate_actions(const torch::Tensor& obs, const torch::Tensor& mask,
                                    const torch::Tensor& actions, bool all_rows_real);

  // (B, lstm_hidden + 6): the LSTM's last hidden state and o_0 of the closest (last) row.
  torch::Tensor features(const torch::Tensor& obs, const torch::Tensor& mask, bool all_rows_real);
  torch::Tensor lstm_masked(const torch::Tensor& obs, const torch::Tensor& mask);  // (B, hidden)
  torch::Tensor lstm_fused(const torch::Tensor& obs);                              // (B, hidden)

  const torch::Tensor& log_std() const { return log_std_; }
  const PolicyConfig& config() const { return config_; }
  int row_size() const { return row_size_; }

  // Submodules, public for the TorchScript export.
  torch::nn::LSTM lstm{nullptr};
  std::vector<torch::nn::Linear> pi_layers, v_layers;
  torch::nn::Linear pi_out{nullptr}, v_out{nullptr};

 private:
  torch::Tensor activation(const torch::Tensor& x) const;

  PolicyConfig config_;
  int row_size_;
  torch::Tensor log_std_;
};
TORCH_MODULE(ActorCritic);

// Diagonal Gaussian helpers (summed over the action dimensions).
torch::Tensor gaussian_log_prob(const torch::Tensor& actions, const torch::Tensor& mean,
                                const torch::Tensor& log_std);
torch::Tensor gaussian_entropy(const torch::Tensor& log_std, int64_t batch);

// A self-contained TorchScript module: forward(obs, mask) -> deterministic action mean (B, 2)
// (unclipped), evaluate(obs, mask) -> (mean, log_std, value), and the layout as attributes.
// Loads with torch::jit::load and Python's torch.jit.load.
torch::jit::Module make_torchscript(ActorCritic& model, const PolicyModelInfo& info);
// A 64-bit FNV-1a hash (hex) of a policy module's parameters and layout attributes: written into
// model.pt as `content_hash` and checked by load_policy_runner, so damaged tensor data is
// refused instead of acting with changed weights.
std::string policy_content_hash(const torch::jit::Module& module);
void export_torchscript(ActorCritic& model, const PolicyModelInfo& info, const std::string& path);

}  // namespace sinav::rl
