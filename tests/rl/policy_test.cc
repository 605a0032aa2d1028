#include "rl/policy.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <cstdio>
#include <fstream>
#include <memory>

#include "rl/policy_fixtures.h"
#include "sinav/rl/policy_file.h"

namespace sinav::rl {
namespace {

using test::kRow;
using test::make_model;
using test::temp_path;

// n real rows (random), padded in front to `rows` with garbage that the mask must hide.
void make_obs(int n, int rows, torch::Tensor* obs, torch::Tensor* mask, uint64_t seed = 1) {
  torch::manual_seed(seed);
  const torch::Tensor real = torch::randn({3, n, kRow});
  *obs = torch::cat({torch::full({3, rows - n, kRow}, 123.0f), real}, 1);
  *mask = torch::cat({torch::zeros({3, rows - n}), torch::ones({3, n})}, 1);
}

TEST(Policy, PaddingRowsDoNotChangeTheOutput) {
  ActorCritic model = make_model();
  torch::NoGradGuard g;
  torch::Tensor obs3, mask3, obs7, mask7;
  make_obs(3, 3, &obs3, &mask3);
  make_obs(3, 7, &obs7, &mask7);
  const PolicyOutput a = model->forward(obs3, mask3, /*all_rows_real=*/true);
  const PolicyOutput b = model->forward(obs7, mask7, /*all_rows_real=*/false);
  EXPECT_TRUE(torch::allclose(a.mean, b.mean, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(a.value, b.value, 1e-5, 1e-6));
}

TEST(Policy, ManualAndFusedLstmAgree) {
  ActorCritic model = make_model();
  torch::NoGradGuard g;
  torch::Tensor obs, mask;
  make_obs(7, 7, &obs, &mask);
  const torch::Tensor fused = model->lstm_fused(obs);
  const torch::Tensor manual = model->lstm_masked(obs, mask);
  EXPECT_TRUE(torch::allclose(fused, manual, 1e-5, 1e-6)) << (fused - manual).abs().max();
}

TEST(Policy, GradientsAgreeBetweenLstmPaths) {
  ActorCritic model = make_model();
  torch::Tensor obs, mask;
  make_obs(7, 7, &obs, &mask);
  model->zero_grad();
  model->forward(obs, mask, true).value.sum().backward();
  const torch::Tensor g1 = model->lstm->named_parameters()["weight_hh_l0"].grad().clone();
  model->zero_grad();
  model->forward(obs, mask, false).value.sum().backward();
  const torch::Tensor g2 = model->lstm->named_parameters()["weight_hh_l0"].grad().clone();
  EXPECT_TRUE(torch::allclose(g1, g2, 1e-4, 1e-6));
}

TEST(Policy, RobotPartIsConcatenated) {
  ActorCritic model = make_model();
  torch::NoGradGuard g;
  torch::Tensor obs, mask;
  make_obs(2, 4, &obs, &mask);
  const torch::Tensor f = model->features(obs, mask, false);
  ASSERT_EQ(f.size(1), 64 + 6);
  EXPECT_TRUE(torch::equal(f.narrow(1, 64, 6), obs.select(1, 3).narrow(1, 0, 6)));
}

TEST(TorchScript, ExportedModuleGivesTheLiveActions) {
  ActorCritic model = make_model();
  {
    torch::NoGradGuard g;  // make the outputs non-trivial
    model->pi_out->weight.normal_(0.0, 0.3);
    model->log_std().fill_(-0.5);
  }
  const std::string path = temp_path("policy.pt");
  export_torchscript(model, PolicyModelInfo{}, path);
  torch::jit::Module loaded = torch::jit::load(path);
  torch::NoGradGuard g;
  for (int n : {7, 3}) {
    torch::Tensor obs, mask;
    make_obs(n, 7, &obs, &mask, 11 + n);
    const PolicyOutput live = model->forward(obs, mask, n == 7);
    const torch::Tensor mean = loaded.forward({obs, mask}).toTensor();
    EXPECT_TRUE(torch::allclose(mean, live.mean, 1e-5, 1e-5)) << (mean - live.mean).abs().max();
    auto all = loaded.get_method("evaluate")({obs, mask}).toTuple();
    EXPECT_TRUE(torch::allclose(all->elements()[2].toTensor(), live.value, 1e-5, 1e-5));
    EXPECT_TRUE(torch::equal(all->elements()[1].toTensor(), model->log_std()));

    // The torch-free runner: the same means, clipped to [-1, 1].
    std::unique_ptr<PolicyRunner> runner = load_policy_runner(path);
    EXPECT_EQ(runner->history(), 15);
    EXPECT_EQ(runner->max_humans(), 7);
    EXPECT_EQ(runner->row_size(), kRow);
    std::vector<float> out(3 * 2);
    const torch::Tensor oc = obs.contiguous(), mc = mask.contiguous();
    runner->act(oc.data_ptr<float>(), mc.data_ptr<float>(), 3, out.data());
    const torch::Tensor clipped = live.mean.clamp(-1, 1);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(out[i], clipped.view(-1)[i].item<float>(), 1e-5);
  }
}

}  // namespace
}  // namespace sinav::rl
