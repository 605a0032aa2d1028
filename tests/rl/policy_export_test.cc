// model.pt from named tensors (src/rl/policy_export.cc, what sinav.sb3.export calls): the same
// bytes as the trainer's export of the same parameters, and one clear error for a tensor that is
// missing, unknown, repeated, of another shape or not finite.
#include "sinav/rl/policy_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "nn/actor_critic.h"
#include "rl/learner.h"
#include "rl/learner_torch.h"
#include "rl/policy_fixtures.h"
#include "sinav/base/files.h"
#include "sinav/rl/policy_file.h"

namespace sinav {
namespace {

using rl::test::temp_path;

// A small network with two policy layers and tanh, in a config that differs from the defaults
// in what the model file records (history, reward model).
ExperimentConfig small_config() {
  ExperimentConfig c;
  c.env.observation.history = 2;
  c.env.observation.max_humans = 5;
  c.env.reward_model = RewardModel::kSociallyAware;
  c.policy.lstm_hidden = 6;
  c.policy.policy_layers = {12, 10};
  c.policy.value_layers = {8};
  c.policy.activation = Activation::kTanh;
  return c;
}

// The parameters of the seeded network as named tensors, nn's layout cut into its tensors.
std::vector<NamedTensor> named_tensors(const ExperimentConfig& c, const std::vector<float>& flat) {
  std::vector<NamedTensor> out;
  for (const nn::ParamTensor& t : nn::param_layout(rl::net_shape(c)).tensors) {
    out.push_back({t.name, t.shape,
                   std::vector<float>(flat.begin() + t.offset, flat.begin() + t.offset + t.size)});
  }
  return out;
}

std::string error_of(const ExperimentConfig& c, const std::vector<NamedTensor>& tensors) {
  try {
    export_named_policy(c, tensors, temp_path("export_error.pt"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PolicyExport, NamedTensorsWriteTheTrainersFileByteForByte) {
  const ExperimentConfig c = small_config();
  const std::vector<float> flat = rl::torch_initial_params(c);
  const std::string ours = temp_path("export_named.pt"), trainers = temp_path("export_flat.pt");
  std::vector<NamedTensor> tensors = named_tensors(c, flat);
  std::reverse(tensors.begin(), tensors.end());  // the order they come in does not matter
  export_named_policy(c, tensors, ours);
  rl::export_policy(c, flat, trainers);
  EXPECT_EQ(read_file(ours), read_file(trainers));
  const auto runner = load_policy_runner(ours);
  EXPECT_EQ(runner->inference(), "fused");
  EXPECT_EQ(runner->history(), 2);
  EXPECT_EQ(runner->info().lstm_hidden, 6);
  EXPECT_EQ(runner->info().reward_model, "socially_aware");
}

TEST(PolicyExport, RefusesTensorsThatAreNotTheNetworks) {
  const ExperimentConfig c = small_config();
  const std::vector<NamedTensor> good = named_tensors(c, rl::torch_initial_params(c));
  std::vector<NamedTensor> t = good;
  t.erase(t.begin() + 1);
  EXPECT_EQ(error_of(c, t), "policy tensor 'lstm.weight_hh_l0' (24, 6) is missing");
  t = good;
  t.push_back({"pi2.weight", {2, 10}, std::vector<float>(20, 0.0f)});
  EXPECT_EQ(error_of(c, t), "policy tensor 'pi2.weight' is not one of the network's");
  t = good;
  t.push_back(good[0]);
  EXPECT_EQ(error_of(c, t), "policy tensor 'lstm.weight_ih_l0' is given twice");
  t = good;
  t.back().shape = {1, 2};
  EXPECT_EQ(error_of(c, t), "policy tensor 'log_std' has shape (1, 2), the network's is (2,)");
  t = good;
  t.back().values[1] = std::nanf("");
  EXPECT_EQ(error_of(c, t), "policy tensor 'log_std' holds a non-finite value");
  ExperimentConfig zero = c;
  zero.policy.value_layers = {0};
  EXPECT_EQ(error_of(zero, good), "policy layer widths must be >= 1, got 0");
}

}  // namespace
}  // namespace sinav
