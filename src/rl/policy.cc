#include "rl/policy.h"

#include <torch/script.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "nn/gaussian.h"
#include "sinav/base/files.h"
#include "sinav/io/model_seal.h"

namespace sinav::rl {
namespace {

using nn::kLogSqrt2Pi;  // the one Gaussian of nn/gaussian.h, as tensors

// Stable-Baselines3's initialisation: orthogonal weights (gain sqrt(2) for hidden layers, 0.01
// for the action mean, 1 for the value head), zero biases. The LSTM keeps torch's default
// (SB3 only re-initialises Linear/Conv layers).
void init_linear(torch::nn::Linear& layer, double gain) {
  torch::NoGradGuard no_grad;
  torch::nn::init::orthogonal_(layer->weight, gain);
  torch::nn::init::zeros_(layer->bias);
}

}  // namespace

ActorCriticImpl::ActorCriticImpl(const PolicyConfig& config, int row_size)
    : config_(config), row_size_(row_size) {
  if (config.lstm_hidden < 1) throw std::invalid_argument("policy.lstm_hidden must be >= 1");
  const int hidden = config.lstm_hidden;
  lstm = register_module(
      "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(row_size, hidden).batch_first(true)));
  const int feat = hidden + kRobotFeatures;
  const double gain = std::sqrt(2.0);
  int in = feat;
  for (size_t i = 0; i < config.policy_layers.size(); ++i) {
    pi_layers.push_back(
        register_module("pi" + std::to_string(i), torch::nn::Linear(in, config.policy_layers[i])));
    init_linear(pi_layers.back(), gain);
    in = config.policy_layers[i];
  }
  pi_out = register_module("pi_out", torch::nn::Linear(in, 2));
  init_linear(pi_out, 0.01);
  in = feat;
  for (size_t i = 0; i < config.value_layers.size(); ++i) {
    v_layers.push_back(
        register_module("v" + std::to_string(i), torch::nn::Linear(in, config.value_layers[i])));
    init_linear(v_layers.back(), gain);
    in = config.value_layers[i];
  }
  v_out = register_module("v_out", torch::nn::Linear(in, 1));
  init_linear(v_out, 1.0);
  log_std_ = register_parameter("log_std", torch::full({2}, config.log_std_init));
}

torch::Tensor ActorCriticImpl::activation(const torch::Tensor& x) const {
  return config_.activation == Activation::kTanh ? torch::tanh(x) : torch::relu(x);
}

torch::Tensor ActorCriticImpl::lstm_fused(const torch::Tensor& obs) {
  auto out = lstm->forward(obs);
  return std::get<0>(std::get<1>(out)).select(0, 0);  // h_n of the (single) layer
}

torch::Tensor ActorCriticImpl::lstm_masked(const torch::Tensor& obs, const torch::Tensor& mask) {
  // The same equations as torch's LSTM (gates i, f, g, o), one row at a time; a row with mask 0
  // leaves (h, c) unchanged, so padding in front never changes the result.
  const int64_t batch = obs.size(0), rows = obs.size(1), hidden = config_.lstm_hidden;
  const torch::Tensor& w_ih = lstm->named_parameters()["weight_ih_l0"];
  const torch::Tensor& w_hh = lstm->named_parameters()["weight_hh_l0"];
  const torch::Tensor bias =
      lstm->named_parameters()["bias_ih_l0"] + lstm->named_parameters()["bias_hh_l0"];
  // Input projections of every row in one matmul: (B, rows, 4H).
  const torch::Tensor xw = torch::nn::functional::linear(obs, w_ih, bias);
  const torch::Tensor keep = (mask > 0.5f).unsqueeze(2);  // (B, rows, 1)
  torch::Tensor h = torch::zeros({batch, hidden}, obs.options());
  torch::Tensor c = torch::zeros({batch, hidden}, obs.options());
  for (int64_t t = 0; t < rows; ++t) {
    const torch::Tensor gates = xw.select(1, t) + torch::mm(h, w_hh.t());
    const auto g = gates.chunk(4, 1);
    const torch::Tensor c_new = torch::sigmoid(g[1]) * c + torch::sigmoid(g[0]) * torch::tanh(g[2]);
    const torch::Tensor h_new = torch::sigmoid(g[3]) * torch::tanh(c_new);
    const torch::Tensor k = keep.select(1, t);
    c = torch::where(k, c_new, c);
    h = torch::where(k, h_new, h);
  }
  return h;
}

torch::Tensor ActorCriticImpl::features(const torch::Tensor& obs, const torch::Tensor& mask,
                                        bool all_rows_real) {
  const torch::Tensor h = all_rows_real ? lstm_fused(obs) : lstm_masked(obs, mask);
  const torch::Tensor robot = obs.select(1, obs.size(1) - 1).narrow(1, 0, kRobotFeatures);
  return torch::cat({h, robot}, 1);
}

PolicyOutput ActorCriticImpl::forward(const torch::Tensor& obs, const torch::Tensor& mask,
                                      bool all_rows_real) {
  const torch::Tensor f = features(obs, mask, all_rows_real);
  torch::Tensor x = f;
  for (auto& layer : pi_layers) x = activation(layer->forward(x));
  torch::Tensor y = f;
  for (auto& layer : v_layers) y = activation(layer->forward(y));
  return {pi_out->forward(x), v_out->forward(y).squeeze(1)};
}

ActionEvaluation ActorCriticImpl::evaluate_actions(const torch::Tensor& obs,
                                                   const torch::Tensor& mask,
                                                   const torch::Tensor& actions,
                                                   bool all_rows_real) {
  PolicyOutput out = forward(obs, mask, all_rows_real);
  return {gaussian_log_prob(actions, out.mean, log_std_), gaussian_entropy(log_std_, obs.size(0)),
          out.value};
}

torch::Tensor gaussian_log_prob(const torch::Tensor& actions, const torch::Tensor& mean,
                                const torch::Tensor& log_std) {
  const torch::Tensor z = (actions - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - kLogSqrt2Pi).sum(1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& log_std, int64_t batch) {
  return (0.5 + kLogSqrt2Pi + log_std).sum().expand({batch});
}

// ---------------------------------------------------------------------------------------------
// TorchScript export

std::string policy_content_hash(const torch::jit::Module& m) {
  uint64_t h = 0xCBF29CE484222325ull;  // 64-bit FNV-1a
  auto mix = [&h](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
  };
  std::vector<std::pair<std::string, torch::Tensor>> params;
  for (const auto& p : m.named_parameters(/*recurse=*/false)) params.emplace_back(p.name, p.value);
  std::sort(params.begin(), params.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, t] : params) {
    const torch::Tensor c = t.contiguous().to(torch::kFloat);
    mix(name.data(), name.size());
    mix(c.data_ptr<float>(), sizeof(float) * static_cast<size_t>(c.numel()));
  }
  // The hashed attributes (SINAV_POLICY_MODEL_ATTRIBUTES) by kind: the integers, the flags (the
  // legacy ego_frame first, false where absent), the strings (the frame among them, where
  // present: older models have ego_frame only, so their hash is what it was), the format.
  auto mix_int = [&](const char* key) {
    const int64_t v = m.attr(key).toInt();
    mix(&v, sizeof v);
  };
  auto mix_bool = [&](const char* key) {
    const bool v = m.hasattr(key) && m.attr(key).toBool();
    mix(&v, sizeof v);
  };
  auto mix_string = [&](const char* key) {
    if (!m.hasattr(key)) return;
    const std::string& v = m.attr(key).toStringRef();
    mix(v.data(), v.size());
  };
  auto if_kind = [](const char* kind, const char* want, bool hashed) {
    return hashed && std::string(kind) == want;
  };
#define SINAV_MIX(kind, name, member, hashed, lo, hi) \
  if (if_kind(#kind, KIND, hashed)) MIXER(#name);
#define KIND "int"
#define MIXER mix_int
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_MIX)
#undef KIND
#undef MIXER
  mix_bool("ego_frame");
#define KIND "bool"
#define MIXER mix_bool
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_MIX)
#undef KIND
#undef MIXER
#define KIND "frame"
#define MIXER mix_string
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_MIX)
#undef KIND
#define KIND "string"
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_MIX)
#undef KIND
#define KIND "cues"
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_MIX)
#undef KIND
#undef MIXER
#undef SINAV_MIX
  mix_string("format");
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

namespace {

// The network's parameters under the names the script reads (the LSTM's two biases summed).
void register_parameters(ActorCritic& model, torch::jit::Module& m) {
  auto param = [&](const std::string& name, const torch::Tensor& t) {
    m.register_parameter(name, t.detach().clone().contiguous(), /*is_buffer=*/false);
  };
  auto params = model->lstm->named_parameters();
  param("lstm_w_ih", params["weight_ih_l0"]);
  param("lstm_w_hh", params["weight_hh_l0"]);
  param("lstm_b", params["bias_ih_l0"] + params["bias_hh_l0"]);
  for (size_t i = 0; i < model->pi_layers.size(); ++i) {
    param("pi_w" + std::to_string(i), model->pi_layers[i]->weight);
    param("pi_b" + std::to_string(i), model->pi_layers[i]->bias);
  }
  param("pi_out_w", model->pi_out->weight);
  param("pi_out_b", model->pi_out->bias);
  for (size_t i = 0; i < model->v_layers.size(); ++i) {
    param("v_w" + std::to_string(i), model->v_layers[i]->weight);
    param("v_b" + std::to_string(i), model->v_layers[i]->bias);
  }
  param("v_out_w", model->v_out->weight);
  param("v_out_b", model->v_out->bias);
  param("log_std", model->log_std());
}

// The model file's attributes (SINAV_POLICY_MODEL_ATTRIBUTES), its format and content hash.
void register_attributes(const PolicyModelInfo& info, torch::jit::Module& m) {
  // The attributes in the order of SINAV_POLICY_MODEL_ATTRIBUTES (the file's bytes follow it).
  auto put_int = [&](const char* key, int v) { m.register_attribute(key, c10::IntType::get(), v); };
  auto put_bool = [&](const char* key, bool v) {
    m.register_attribute(key, c10::BoolType::get(), v);
  };
  auto put_string = [&](const char* key, const std::string& v) {
    m.register_attribute(key, c10::StringType::get(), v);
  };
  auto put_frame = [&](const char* key, ObservationFrame v) {
    put_string(key, observation_frame_name(v));
  };
  auto put_cues = [&](const char* key, const ObservationConfig& o) {
    if (!observation_cues(o).empty()) put_string(key, observation_cues(o));
  };
#define SINAV_PUT(kind, name, member, hashed, lo, hi) put_##kind(#name, info.member);
  SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_PUT)
#undef SINAV_PUT
  m.register_attribute("format", c10::StringType::get(), std::string("sinav-policy-1"));
  m.register_attribute("content_hash", c10::StringType::get(), policy_content_hash(m));
}

// The TorchScript of the network: features (the LSTM over the rows, then o_0), the actor's mean,
// the critic's value, forward and evaluate.
std::string policy_script(ActorCritic& model) {
  const int hidden = model->config().lstm_hidden;
  const std::string act =
      model->config().activation == Activation::kTanh ? "torch.tanh" : "torch.relu";
  std::ostringstream s;
  s << "def features(self, obs: Tensor, mask: Tensor) -> Tensor:\n"
    << "    B = obs.size(0)\n"
    << "    T = obs.size(1)\n"
    << "    xw = torch.matmul(obs, self.lstm_w_ih.t()) + self.lstm_b\n"
    << "    h = torch.zeros([B, " << hidden << "], dtype=obs.dtype)\n"
    << "    c = torch.zeros([B, " << hidden << "], dtype=obs.dtype)\n"
    << "    keep = (mask > 0.5).unsqueeze(2)\n"
    << "    for t in range(T):\n"
    << "        g = xw[:, t] + torch.matmul(h, self.lstm_w_hh.t())\n"
    << "        gi = torch.sigmoid(g[:, 0:" << hidden << "])\n"
    << "        gf = torch.sigmoid(g[:, " << hidden << ":" << 2 * hidden << "])\n"
    << "        gg = torch.tanh(g[:, " << 2 * hidden << ":" << 3 * hidden << "])\n"
    << "        go = torch.sigmoid(g[:, " << 3 * hidden << ":" << 4 * hidden << "])\n"
    << "        c_new = gf * c + gi * gg\n"
    << "        h_new = go * torch.tanh(c_new)\n"
    << "        k = keep[:, t]\n"
    << "        c = torch.where(k, c_new, c)\n"
    << "        h = torch.where(k, h_new, h)\n"
    << "    return torch.cat([h, obs[:, T - 1, 0:" << kRobotFeatures << "]], 1)\n\n";
  s << "def mean_of(self, f: Tensor) -> Tensor:\n    x = f\n";
  for (size_t i = 0; i < model->pi_layers.size(); ++i) {
    s << "    x = " << act << "(torch.addmm(self.pi_b" << i << ", x, self.pi_w" << i << ".t()))\n";
  }
  s << "    return torch.addmm(self.pi_out_b, x, self.pi_out_w.t())\n\n";
  s << "def value_of(self, f: Tensor) -> Tensor:\n    y = f\n";
  for (size_t i = 0; i < model->v_layers.size(); ++i) {
    s << "    y = " << act << "(torch.addmm(self.v_b" << i << ", y, self.v_w" << i << ".t()))\n";
  }
  s << "    return torch.addmm(self.v_out_b, y, self.v_out_w.t()).squeeze(1)\n\n";
  s << "def forward(self, obs: Tensor, mask: Tensor) -> Tensor:\n"
    << "    return self.mean_of(self.features(obs, mask))\n\n"
    << "def evaluate(self, obs: Tensor, mask: Tensor) -> Tuple[Tensor, Tensor, Tensor]:\n"
    << "    f = self.features(obs, mask)\n"
    << "    return self.mean_of(f), self.log_std, self.value_of(f)\n";
  return s.str();
}

}  // namespace

torch::jit::Module make_torchscript(ActorCritic& model, const PolicyModelInfo& given) {
  torch::NoGradGuard no_grad;
  PolicyModelInfo info = given;
  info.lstm_hidden = model->config().lstm_hidden;  // the network's, whatever the caller said
  torch::jit::Module m("SinavPolicy");
  register_parameters(model, m);
  register_attributes(info, m);  // after the parameters: the content hash covers them
  m.define(policy_script(model));
  m.eval();
  return m;
}

void export_torchscript(ActorCritic& model, const PolicyModelInfo& info, const std::string& path) {
  torch::jit::Module m = make_torchscript(model, info);
  std::ostringstream zip;
  m.save(zip);
  write_file_atomic(path, seal_model_file(zip.str()));
}

}  // namespace sinav::rl
