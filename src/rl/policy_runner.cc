#include "sinav/policy_runner.h"

#include <torch/script.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "rl/torch_setup.h"

namespace sinav {
namespace {

std::string trim_c10(std::string what) {
  const size_t nl = what.find("\nException raised from");
  if (nl != std::string::npos) what.resize(nl);
  return what;
}

class TorchScriptRunner final : public PolicyRunner {
 public:
  TorchScriptRunner(torch::jit::Module module, PolicyModelInfo info, std::string path)
      : module_(std::move(module)) {
    info_ = std::move(info);
    path_ = std::move(path);
  }

  void act(const float* obs, const float* mask, int batch, int rows, float* out) override {
    if (batch <= 0) return;
    c10::InferenceMode guard;
    const torch::Tensor o = torch::from_blob(const_cast<float*>(obs),
                                             {batch, rows, static_cast<int64_t>(info_.row_size)});
    const torch::Tensor m = torch::from_blob(const_cast<float*>(mask), {batch, rows});
    const torch::Tensor a =
        module_.forward({o, m}).toTensor().clamp(-1.0, 1.0).contiguous().to(torch::kFloat);
    std::copy(a.data_ptr<float>(), a.data_ptr<float>() + 2 * batch, out);
  }

 private:
  torch::jit::Module module_;
};

}  // namespace

std::unique_ptr<PolicyRunner> PolicyRunner::load(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("policy model " + path + " does not exist");
  }
  rl::configure_torch_threads(1);
  torch::jit::Module m;
  try {
    m = torch::jit::load(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot load policy model " + path +
                             " (not a TorchScript file or corrupt): " + trim_c10(e.what()));
  }
  PolicyModelInfo info;
  try {
    if (!m.hasattr("format") || m.attr("format").toStringRef() != "sinav-policy-1") {
      throw std::runtime_error("no format attribute sinav-policy-1");
    }
    info.history = static_cast<int>(m.attr("history").toInt());
    info.max_humans = static_cast<int>(m.attr("max_humans").toInt());
    info.row_size = static_cast<int>(m.attr("row_size").toInt());
    info.ego_frame = m.attr("ego_frame").toBool();
    // Models written before observation.normalize existed saw unscaled observations.
    info.normalize = m.hasattr("normalize") && m.attr("normalize").toBool();
    info.lstm_hidden = static_cast<int>(m.attr("lstm_hidden").toInt());
    info.kinematics = m.attr("kinematics").toStringRef();
    info.reward_model = m.attr("reward_model").toStringRef();
    info.sinav_version = m.attr("sinav_version").toStringRef();
  } catch (const std::exception& e) {
    throw std::runtime_error(
        "policy model " + path +
        " is a TorchScript file but not a sinav policy: " + trim_c10(e.what()));
  }
  m.eval();
  return std::make_unique<TorchScriptRunner>(std::move(m), std::move(info), path);
}

void PolicyRunner::check_compatible(const ObservationConfig& obs, Kinematics kinematics) const {
  std::string diff;
  if (obs.history != info_.history) {
    diff += " history k: expected " + std::to_string(info_.history) + ", got " +
            std::to_string(obs.history) + ";";
  }
  if (obs.row_size() != info_.row_size) {
    diff += " row size: expected " + std::to_string(info_.row_size) + ", got " +
            std::to_string(obs.row_size()) + ";";
  }
  if (obs.ego_frame != info_.ego_frame) {
    diff += std::string(" frame: expected ") + (info_.ego_frame ? "ego" : "world") + ", got " +
            (obs.ego_frame ? "ego" : "world") + ";";
  }
  if (obs.normalize != info_.normalize) {
    diff += std::string(" observation.normalize: expected ") + (info_.normalize ? "true" : "false") +
            ", got " + (obs.normalize ? "true" : "false") + ";";
  }
  const std::string k = kinematics == Kinematics::kHolonomic ? "holonomic" : "unicycle";
  if (k != info_.kinematics)
    diff += " kinematics: expected " + info_.kinematics + ", got " + k + ";";
  if (!diff.empty()) {
    diff.pop_back();
    throw std::runtime_error("policy model " + path_ + " does not fit these observations:" + diff);
  }
}

}  // namespace sinav
