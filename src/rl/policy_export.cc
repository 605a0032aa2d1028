#include "sinav/rl/policy_export.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "nn/actor_critic.h"
#include "rl/learner.h"

namespace sinav {
namespace {

std::string shape_text(const std::vector<long>& shape) {
  std::string s = "(";
  for (size_t d = 0; d < shape.size(); ++d) s += (d ? ", " : "") + std::to_string(shape[d]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

void export_named_policy(const ExperimentConfig& config, const std::vector<NamedTensor>& tensors,
                         const std::string& path) {
  for (const std::vector<int>* widths :
       {&config.policy.policy_layers, &config.policy.value_layers}) {
    for (int w : *widths) {
      if (w < 1) {
        throw std::invalid_argument("policy layer widths must be >= 1, got " + std::to_string(w));
      }
    }
  }
  const nn::ParamLayout layout = nn::param_layout(rl::net_shape(config));
  std::map<std::string, const nn::ParamTensor*> expected;
  for (const nn::ParamTensor& t : layout.tensors) expected[t.name] = &t;
  std::vector<float> params(layout.total, 0.0f);
  std::map<std::string, bool> given;
  for (const NamedTensor& t : tensors) {
    const auto it = expected.find(t.name);
    if (it == expected.end()) {
      throw std::invalid_argument("policy tensor '" + t.name + "' is not one of the network's");
    }
    if (!given.emplace(t.name, true).second) {
      throw std::invalid_argument("policy tensor '" + t.name + "' is given twice");
    }
    const nn::ParamTensor& want = *it->second;
    if (t.shape != want.shape || t.values.size() != want.size) {
      throw std::invalid_argument("policy tensor '" + t.name + "' has shape " +
                                  shape_text(t.shape) + ", the network's is " +
                                  shape_text(want.shape));
    }
    for (float v : t.values) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("policy tensor '" + t.name + "' holds a non-finite value");
      }
    }
    std::copy(t.values.begin(), t.values.end(), params.begin() + want.offset);
  }
  for (const nn::ParamTensor& t : layout.tensors) {
    if (!given.count(t.name)) {
      throw std::invalid_argument("policy tensor '" + t.name + "' " + shape_text(t.shape) +
                                  " is missing");
    }
  }
  rl::export_policy(config, params, path);
}

}  // namespace sinav
