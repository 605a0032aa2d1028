#include "sinav/rl/policy_file.h"

#include <torch/script.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "rl/fused_runner.h"
#include "rl/policy.h"
#include "sinav/base/files.h"
#include "sinav/io/model_seal.h"
#include "sinav/rl/torch_setup.h"

namespace sinav {
namespace {

std::string trim_c10(std::string what) {
  const size_t nl = what.find("\nException raised from");
  if (nl != std::string::npos) what.resize(nl);
  return what;
}

// The last non-empty line of a message (a TorchScript traceback ends with the error raised).
std::string last_line(const std::string& what) {
  const size_t end = what.find_last_not_of(" \n");
  if (end == std::string::npos) return what;
  const size_t newline = what.rfind('\n', end);
  const size_t begin = newline == std::string::npos ? 0 : newline + 1;
  return what.substr(begin, end + 1 - begin);
}

class TorchScriptRunner final : public PolicyRunner {
 public:
  TorchScriptRunner(torch::jit::Module module, PolicyModelInfo info, std::string path)
      : module_(std::move(module)) {
    info_ = std::move(info);
    path_ = std::move(path);
    inference_ = "torchscript";
  }

  void act(const float* obs, const float* mask, int batch, int rows, float* out) override {
    if (batch <= 0) return;
    c10::InferenceMode guard;
    const torch::Tensor o = torch::from_blob(const_cast<float*>(obs),
                                             {batch, rows, static_cast<int64_t>(info_.row_size)});
    const torch::Tensor m = torch::from_blob(const_cast<float*>(mask), {batch, rows});
    c10::IValue result;
    try {
      result = module_.forward({o, m});
    } catch (const std::exception& e) {
      // TorchScript's message is a multi-line traceback; its last line says what was raised.
      throw std::runtime_error("policy model " + path_ +
                               " failed in forward: " + last_line(e.what()));
    }
    if (!result.isTensor()) {
      throw std::runtime_error("policy model " + path_ + ": forward returned " + result.tagKind() +
                               ", expected a tensor of actions (batch, 2)");
    }
    const torch::Tensor raw = result.toTensor();
    if (raw.dim() != 2 || raw.size(0) != batch || raw.size(1) != 2) {
      std::ostringstream shape;
      shape << raw.sizes();
      throw std::runtime_error("policy model " + path_ + ": forward returned shape " + shape.str() +
                               ", expected (" + std::to_string(batch) + ", 2)");
    }
    const torch::Tensor a = raw.to(torch::kFloat).clamp(-1.0, 1.0).contiguous();
    std::copy(a.data_ptr<float>(), a.data_ptr<float>() + 2 * batch, out);
  }

 private:
  torch::jit::Module module_;
};

// The observation frame a model was trained in: its `frame` attribute, or for models written
// before observation.frame existed, the `ego_frame` flag (true: the heading frame).
ObservationFrame model_frame(const torch::jit::Module& m) {
  if (!m.hasattr("frame")) {
    return m.attr("ego_frame").toBool() ? ObservationFrame::kHeading : ObservationFrame::kWorld;
  }
  const std::string& name = m.attr("frame").toStringRef();
  const std::optional<ObservationFrame> frame = observation_frame_names().find(name);
  if (!frame) throw std::runtime_error("unknown observation frame '" + name + "'");
  return *frame;
}

// The readers of the attribute kinds of SINAV_POLICY_MODEL_ATTRIBUTES.
// An integer, refused outside [lo, hi] (a cast would wrap 2^32 + 15 to 15).
void read_int(const torch::jit::Module& m, const char* key, int64_t lo, int64_t hi, int* out) {
  const int64_t v = m.attr(key).toInt();
  if (v < lo || v > hi) {
    throw std::runtime_error(std::string("attribute ") + key + " = " + std::to_string(v) +
                             " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "]");
  }
  *out = static_cast<int>(v);
}
// Models written before a flag existed (normalize) have it false.
void read_bool(const torch::jit::Module& m, const char* key, int64_t, int64_t, bool* out) {
  *out = m.hasattr(key) && m.attr(key).toBool();
}
void read_string(const torch::jit::Module& m, const char* key, int64_t, int64_t, std::string* out) {
  *out = m.attr(key).toStringRef();
}
void read_frame(const torch::jit::Module& m, const char*, int64_t, int64_t, ObservationFrame* out) {
  *out = model_frame(m);
}
// Models of the paper's rows have no `cues` attribute.
void read_cues(const torch::jit::Module& m, const char* key, int64_t, int64_t,
               ObservationConfig* out) {
  set_observation_cues(m.hasattr(key) ? m.attr(key).toStringRef() : "", out);
}

// Larger than any policy sinav writes (the paper's network is 0.8 MB): refused unread.
constexpr size_t kMaxModelBytes = size_t{1} << 30;

}  // namespace

std::unique_ptr<PolicyRunner> load_policy_runner(const std::string& path,
                                                 PolicyInference inference) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("policy model " + path + " does not exist");
  }
  if (std::filesystem::is_directory(path)) {
    throw std::runtime_error("policy model " + path + " is a directory, not a model file");
  }
  // The bytes are checked before libtorch parses them: a damaged archive can crash its parser.
  const std::string bytes = read_file(path, kMaxModelBytes);
  check_model_seal(bytes, path);
  rl::configure_torch_threads(1);
  torch::jit::Module m;
  try {
    std::istringstream in(bytes);
    m = torch::jit::load(in);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot load policy model " + path +
                             " (not a TorchScript file or corrupt): " + trim_c10(e.what()));
  }
  PolicyModelInfo info;
  try {
    if (!m.hasattr("format") || m.attr("format").toStringRef() != "sinav-policy-1") {
      throw std::runtime_error("no format attribute sinav-policy-1");
    }
#define SINAV_READ(kind, name, member, hashed, lo, hi) read_##kind(m, #name, lo, hi, &info.member);
    SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_READ)
#undef SINAV_READ
  } catch (const std::exception& e) {
    throw std::runtime_error(
        "policy model " + path +
        " is a TorchScript file but not a sinav policy: " + trim_c10(e.what()));
  }
  // Models written before content_hash existed load without the check.
  if (m.hasattr("content_hash") &&
      m.attr("content_hash").toStringRef() != rl::policy_content_hash(m)) {
    throw std::runtime_error("policy model " + path +
                             " is damaged: its content hash does not match its parameters");
  }
  if (info.row_size != info.observation.row_size() ||
      (info.kinematics != "unicycle" && info.kinematics != "holonomic")) {
    throw std::runtime_error("policy model " + path + " has inconsistent attributes (history " +
                             std::to_string(info.observation.history) + ", row size " +
                             std::to_string(info.row_size) + ", kinematics '" + info.kinematics +
                             "')");
  }
  m.eval();
  auto runner = std::make_unique<TorchScriptRunner>(m, info, path);
  // One action of a zero observation now, so that a model that runs but returns the wrong shape
  // (or throws) fails at load with its name, not in the middle of an evaluation.
  const int rows = runner->max_humans();
  const std::vector<float> obs(static_cast<size_t>(rows) * runner->row_size(), 0.0f);
  const std::vector<float> mask(static_cast<size_t>(rows), 1.0f);
  float action[2];
  try {
    runner->act(obs.data(), mask.data(), 1, rows, action);
  } catch (const std::exception& e) {
    throw std::runtime_error("policy model " + path +
                             " fails on a zero observation: " + trim_c10(e.what()));
  }
  if (inference == PolicyInference::kFused) {
    if (std::unique_ptr<PolicyRunner> fused = rl::make_fused_runner(m, info, path)) return fused;
  }
  return runner;
}

}  // namespace sinav
