#include "rl/fused_runner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include "nn/actor_critic.h"
#include "nn/inference_weights.h"
#include "sinav/base/rng.h"
#include "sinav/base/signals_held.h"
#include "sinav/env/observation.h"

namespace sinav::rl {
namespace {

// The exported network's shape and its parameters in nn's flat layout, read from the module's
// parameters by the names the exporter gives them (src/rl/policy.cc, register_parameters).
// nullopt when a name is missing or a shape does not fit.
struct FusedNetwork {
  nn::NetShape shape;  // rows: the model's training rows (the runner re-shapes per call)
  std::vector<float> params;
};

// The exporter's name of nn's tensor `name`: lstm.weight_ih_l0 -> lstm_w_ih, lstm.bias_ih_l0 ->
// lstm_b (both biases summed), pi0.weight -> pi_w0, pi_out.bias -> pi_out_b, log_std.
std::string file_name(const std::string& name) {
  if (name == "lstm.weight_ih_l0") return "lstm_w_ih";
  if (name == "lstm.weight_hh_l0") return "lstm_w_hh";
  if (name == "lstm.bias_ih_l0") return "lstm_b";
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return name;
  const std::string layer = name.substr(0, dot);
  const std::string kind = name.compare(dot + 1, std::string::npos, "weight") == 0 ? "w" : "b";
  const size_t digit = layer.find_first_of("0123456789");
  if (digit == std::string::npos) return layer + "_" + kind;  // pi_out, v_out
  return layer.substr(0, digit) + "_" + kind + layer.substr(digit);
}

std::optional<FusedNetwork> read_network(const torch::jit::Module& module, int row_size) {
  std::map<std::string, torch::Tensor> named;
  for (const auto& p : module.named_parameters(/*recurse=*/false)) {
    named[p.name] = p.value.detach().to(torch::kFloat).contiguous();
  }
  auto get = [&](const std::string& name) -> const torch::Tensor* {
    const auto it = named.find(name);
    return it == named.end() ? nullptr : &it->second;
  };
  const torch::Tensor* w_hh = get("lstm_w_hh");
  if (w_hh == nullptr || w_hh->dim() != 2) return std::nullopt;
  FusedNetwork net;
  net.shape.rows = 1;
  net.shape.row_size = row_size;
  net.shape.robot_part = kRobotFeatures;
  net.shape.hidden = static_cast<int>(w_hh->size(1));
  auto widths = [&](const std::string& prefix) {
    std::vector<int> w;
    for (int i = 0; const torch::Tensor* t = get(prefix + std::to_string(i)); ++i) {
      w.push_back(static_cast<int>(t->size(0)));
    }
    return w;
  };
  net.shape.policy_layers = widths("pi_w");
  net.shape.value_layers = widths("v_w");
  // The activation is in the script, not in the parameters: the mean's graph names it.
  const auto mean_of = module.find_method("mean_of");
  if (!mean_of) return std::nullopt;
  net.shape.tanh = mean_of->graph()->toString().find("aten::tanh") != std::string::npos;

  const nn::ParamLayout layout = nn::param_layout(net.shape);
  net.params.assign(layout.total, 0.0f);
  size_t used = 0;
  for (const nn::ParamTensor& t : layout.tensors) {
    if (t.name == "lstm.bias_hh_l0") continue;  // summed into lstm_b by the exporter: stays 0
    const torch::Tensor* p = get(file_name(t.name));
    if (p == nullptr || static_cast<size_t>(p->numel()) != t.size) return std::nullopt;
    for (size_t d = 0; d < t.shape.size(); ++d) {
      if (p->dim() != static_cast<int64_t>(t.shape.size()) || p->size(d) != t.shape[d]) {
        return std::nullopt;
      }
    }
    std::copy_n(p->data_ptr<float>(), t.size, net.params.data() + t.offset);
    ++used;
  }
  if (used != named.size()) return std::nullopt;  // a parameter the network does not have
  return net;
}

class FusedRunner final : public PolicyRunner {
 public:
  FusedRunner(FusedNetwork net, PolicyModelInfo info, std::string path)
      : shape_(std::move(net.shape)), params_(std::move(net.params)) {
    info_ = std::move(info);
    path_ = std::move(path);
    inference_ = "fused";
  }

  void act(const float* obs, const float* mask, int batch, int rows, float* out) override {
    if (batch <= 0) return;
    means(obs, mask, batch, rows, out);
    for (int i = 0; i < batch * nn::kActionSize; ++i) out[i] = std::clamp(out[i], -1.0f, 1.0f);
  }

  // The Gaussian means (batch, 2), unclipped.
  void means(const float* obs, const float* mask, int batch, int rows, float* out) {
    if (rows < 1) {
      throw std::runtime_error("policy model " + path_ + ": an observation needs at least one row");
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const size_t F = static_cast<size_t>(info_.row_size);
    // Padding rows come first and leave the LSTM's state at zero, so the rows before the first
    // real one (of any observation of the batch) are skipped: on a recorded scene most of the
    // rows are padding. The last row is always read (its o_0 is the robot's part).
    int first = rows - 1;
    for (int b = 0; b < batch; ++b) {
      for (int t = 0; t < first; ++t) {
        if (mask[static_cast<size_t>(b) * rows + t] > 0.5f) {
          first = t;
          break;
        }
      }
    }
    const int used = rows - first;
    Net& net = net_for(used);
    const float* o = obs + first * F;
    const float* m = mask + first;
    if (batch > 1 && first > 0) {  // the rows of each observation gathered contiguously
      gathered_obs_.resize(static_cast<size_t>(batch) * used * F);
      gathered_mask_.resize(static_cast<size_t>(batch) * used);
      for (int b = 0; b < batch; ++b) {
        std::copy_n(obs + (static_cast<size_t>(b) * rows + first) * F, used * F,
                    gathered_obs_.data() + static_cast<size_t>(b) * used * F);
        std::copy_n(mask + static_cast<size_t>(b) * rows + first, used,
                    gathered_mask_.data() + static_cast<size_t>(b) * used);
      }
      o = gathered_obs_.data();
      m = gathered_mask_.data();
    }
    const SignalsHeld held;  // one mask change for the forward's products (base/signals_held.h)
    net.weights.forward(o, m, batch, &net.workspace, /*with_value=*/false);
    std::copy_n(net.workspace.mean.data(), static_cast<size_t>(batch) * nn::kActionSize, out);
  }

 private:
  struct Net {
    Net(const nn::NetShape& shape, const float* params) : network(shape) {
      weights.set(network, params);
    }
    nn::ActorCritic network;
    nn::InferenceWeights weights;
    nn::Workspace workspace;
  };

  // The network for `rows` rows (the parameters do not depend on it), made once per count.
  Net& net_for(int rows) {
    auto it = nets_.find(rows);
    if (it == nets_.end()) {
      nn::NetShape shape = shape_;
      shape.rows = rows;
      it = nets_.emplace(rows, std::make_unique<Net>(shape, params_.data())).first;
    }
    return *it->second;
  }

  nn::NetShape shape_;
  std::vector<float> params_;
  std::mutex mutex_;  // act may be called from several threads (Python, a user's evaluator)
  std::map<int, std::unique_ptr<Net>> nets_;
  std::vector<float> gathered_obs_, gathered_mask_;
};

// The largest difference between the fused means and the TorchScript forward's on a probe batch
// of random observations, with none, some and all but the last row padding.
double probe_difference(torch::jit::Module module, FusedRunner& fused, int rows, int row_size) {
  constexpr int kBatch = 3;
  Rng rng(0x5eed);
  std::vector<float> obs(static_cast<size_t>(kBatch) * rows * row_size);
  for (float& v : obs) v = static_cast<float>(rng.uniform(-1.0, 1.0));
  std::vector<float> mask(static_cast<size_t>(kBatch) * rows, 1.0f);
  for (int t = 0; t < rows / 2; ++t) mask[rows + t] = 0.0f;
  for (int t = 0; t + 1 < rows; ++t) mask[2 * rows + t] = 0.0f;
  torch::Tensor expected;
  {
    c10::InferenceMode guard;
    const torch::Tensor o = torch::from_blob(obs.data(), {kBatch, rows, row_size});
    const torch::Tensor m = torch::from_blob(mask.data(), {kBatch, rows});
    expected = module.forward({o, m}).toTensor().to(torch::kFloat).contiguous();
  }
  double worst = 0.0;
  for (int b = 0; b < kBatch; ++b) {  // one at a time, as the evaluator calls it
    float mean[nn::kActionSize];
    fused.means(obs.data() + static_cast<size_t>(b) * rows * row_size,
                mask.data() + static_cast<size_t>(b) * rows, 1, rows, mean);
    for (int j = 0; j < nn::kActionSize; ++j) {
      const double want = expected[b][j].item<float>();
      const double d = std::fabs(mean[j] - want) / (1.0 + std::fabs(want));
      worst = std::isnan(d) ? 1.0 : std::max(worst, d);
    }
  }
  return worst;
}

}  // namespace

std::unique_ptr<PolicyRunner> make_fused_runner(const torch::jit::Module& module,
                                                const PolicyModelInfo& info,
                                                const std::string& path) {
  std::optional<FusedNetwork> net;
  try {
    net = read_network(module, info.row_size);
  } catch (const std::exception&) {
    return nullptr;  // shapes the fused network cannot take (nn::param_layout refuses them)
  }
  if (!net || net->shape.hidden != info.lstm_hidden) return nullptr;
  auto runner = std::make_unique<FusedRunner>(std::move(*net), info, path);
  // The fused kernels' exp is within ~1 ulp of libm's and the sums run in another order: the
  // means agree to ~1e-6; a different script (a hand-edited file) differs by far more.
  constexpr double kTolerance = 1e-4;
  try {
    if (probe_difference(module, *runner, info.observation.max_humans, info.row_size) >
        kTolerance) {
      return nullptr;
    }
  } catch (const std::exception&) {
    return nullptr;  // the TorchScript forward fails: the caller's zero-observation check says so
  }
  return runner;
}

}  // namespace sinav::rl
