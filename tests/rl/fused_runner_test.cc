// Fused inference of a model.pt (src/rl/fused_runner.cc): the same actions as the file's
// TorchScript to float rounding, for either activation, any number of rows and batches; leading
// padding rows change nothing; a file whose script is not the exporter's network keeps TorchScript.
#include "rl/fused_runner.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rl/policy_fixtures.h"
#include "sinav/base/rng.h"
#include "sinav/rl/policy_file.h"

namespace sinav::rl {
namespace {

using test::kRow;
using test::temp_path;

// The paper's network (or with tanh), its mean's output layer scaled so the actions span
// [-1, 1] instead of the initial ±0.01 (a trained policy's range).
std::string export_model(const std::string& name, const std::string& activation) {
  torch::manual_seed(11);
  PolicyConfig pc;
  pc.activation = activation_names().parse(activation);
  ActorCritic model(pc, kRow);
  {
    torch::NoGradGuard no_grad;
    model->pi_out->weight.mul_(100.0);
    model->pi_out->bias.fill_(0.05);
  }
  const std::string path = temp_path(name);
  export_torchscript(model, PolicyModelInfo{}, path);
  return path;
}

struct Observations {
  int batch, rows;
  std::vector<float> obs, mask;
};

// Random rows; observation b has its first `padding[b]` rows masked out.
Observations random_observations(int rows, const std::vector<int>& padding, uint64_t seed) {
  Observations o{static_cast<int>(padding.size()), rows, {}, {}};
  Rng rng(seed);
  o.obs.resize(static_cast<size_t>(o.batch) * rows * kRow);
  for (float& v : o.obs) v = static_cast<float>(rng.uniform(-2.0, 2.0));
  o.mask.assign(static_cast<size_t>(o.batch) * rows, 1.0f);
  for (int b = 0; b < o.batch; ++b) {
    for (int t = 0; t < padding[b]; ++t) o.mask[static_cast<size_t>(b) * rows + t] = 0.0f;
  }
  return o;
}

std::vector<float> actions(PolicyRunner& runner, const Observations& o) {
  std::vector<float> a(static_cast<size_t>(o.batch) * 2);
  runner.act(o.obs.data(), o.mask.data(), o.batch, o.rows, a.data());
  return a;
}

TEST(FusedInference, ActsAsTheTorchScriptOfTheFile) {
  for (const std::string activation : {"relu", "tanh"}) {
    const std::string path = export_model("fused_" + activation + ".pt", activation);
    std::unique_ptr<PolicyRunner> fused = load_policy_runner(path);
    std::unique_ptr<PolicyRunner> reference =
        load_policy_runner(path, PolicyInference::kTorchScript);
    EXPECT_EQ(fused->inference(), "fused");
    EXPECT_EQ(reference->inference(), "torchscript");
    // Fewer and more rows than the model's 7, one observation and a batch with mixed padding.
    for (int rows : {3, 7, 40}) {
      const Observations one = random_observations(rows, {rows / 2}, 100 + rows);
      const Observations many = random_observations(rows, {0, rows - 1, rows / 3, 1}, 200 + rows);
      for (const Observations* o : {&one, &many}) {
        const std::vector<float> got = actions(*fused, *o), want = actions(*reference, *o);
        int saturated = 0;
        for (size_t i = 0; i < got.size(); ++i) {
          EXPECT_NEAR(got[i], want[i], 1e-5) << activation << " rows " << rows << " value " << i;
          saturated += std::fabs(want[i]) == 1.0f;
        }
        EXPECT_LT(saturated, static_cast<int>(got.size())) << "the actions must say something";
      }
    }
  }
}

TEST(FusedInference, LeadingPaddingRowsChangeNothing) {
  std::unique_ptr<PolicyRunner> fused = load_policy_runner(export_model("fused_pad.pt", "relu"));
  // The same 4 real rows alone and behind 30 padding rows (a recorded scene's observation).
  const Observations real = random_observations(4, {0}, 3);
  Observations padded = random_observations(34, {30}, 4);
  std::copy(real.obs.begin(), real.obs.end(), padded.obs.begin() + 30 * kRow);
  EXPECT_EQ(actions(*fused, real), actions(*fused, padded));
}

TEST(FusedInference, AnotherScriptKeepsItsTorchScript) {
  // sinav's parameters and attributes, but a forward that is not the network's.
  const std::string source = export_model("fused_source.pt", "relu");
  torch::jit::Module exported = torch::jit::load(source);
  torch::jit::Module other("SinavPolicy");
  for (const auto& p : exported.named_parameters(/*recurse=*/false)) {
    other.register_parameter(p.name, p.value.clone(), /*is_buffer=*/false);
  }
  for (const auto& a : exported.named_attributes(/*recurse=*/false)) {
    if (a.value.isTensor() || a.name == "content_hash" || a.name == "training") continue;
    other.register_attribute(a.name, a.value.type(), a.value);
  }
  other.define(
      "def mean_of(self, f: Tensor) -> Tensor:\n"
      "    return f[:, 0:2]\n\n"
      "def forward(self, obs: Tensor, mask: Tensor) -> Tensor:\n"
      "    return torch.zeros([obs.size(0), 2]) + 0.25\n");
  const std::string path = temp_path("fused_other.pt");
  other.save(path);
  std::unique_ptr<PolicyRunner> runner = load_policy_runner(path);
  EXPECT_EQ(runner->inference(), "torchscript");
  const Observations o = random_observations(7, {2}, 5);
  const std::vector<float> a = actions(*runner, o);
  EXPECT_FLOAT_EQ(a[0], 0.25f);
  EXPECT_FLOAT_EQ(a[1], 0.25f);
}

TEST(FusedInference, UnknownInferenceNameIsRefused) {
  EXPECT_EQ(policy_inference_names().parse("torchscript"), PolicyInference::kTorchScript);
  try {
    policy_inference_names().parse("onnx");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'onnx' (valid: fused, torchscript)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sinav::rl
