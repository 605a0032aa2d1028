#include "rl/ppo.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rl/policy.h"

namespace sinav::rl {
namespace {

TEST(PpoLoss, ClippedSurrogateValueLossEntropyOnFixedTensors) {
  PpoConfig c;
  c.normalize_advantage = false;
  c.clip_range = 0.2;
  c.vf_coef = 0.5;
  c.ent_coef = 0.01;
  const torch::Tensor log_prob = torch::tensor({0.0f, std::log(2.0f)});
  const torch::Tensor old_log_prob = torch::tensor({0.0f, 0.0f});  // ratio = [1, 2]
  const torch::Tensor adv = torch::tensor({1.0f, -1.0f});
  const torch::Tensor values = torch::tensor({1.0f, 2.0f});
  const torch::Tensor returns = torch::tensor({0.0f, 4.0f});
  const torch::Tensor entropy = torch::tensor({1.0f, 1.0f});
  const LossTerms t = ppo_loss(log_prob, old_log_prob, adv, values, returns, entropy, c);
  // surrogate: min(1*1, 1*1) = 1; min(-1*2, -1*1.2) = -2 -> policy loss -(1 - 2)/2 = 0.5
  EXPECT_NEAR(t.policy_loss.item<float>(), 0.5, 1e-6);
  EXPECT_NEAR(t.value_loss.item<float>(), (1.0 + 4.0) / 2, 1e-6);
  EXPECT_NEAR(t.entropy_loss.item<float>(), -1.0, 1e-6);
  EXPECT_NEAR(t.loss.item<float>(), 0.5 + 0.5 * 2.5 - 0.01, 1e-6);
  EXPECT_NEAR(t.approx_kl.item<float>(), (1.0 - std::log(2.0)) / 2, 1e-6);
  EXPECT_NEAR(t.clip_fraction.item<float>(), 0.5, 1e-6);
}

TEST(PpoLoss, AdvantagesNormalisedPerMinibatch) {
  PpoConfig c;
  c.normalize_advantage = true;
  // ratio 1 everywhere: policy loss = -mean(normalised adv) = 0 whatever the raw scale.
  const torch::Tensor z = torch::zeros({2});
  const LossTerms t = ppo_loss(z, z, torch::tensor({1.0f, 3.0f}), z, z, z, c);
  EXPECT_NEAR(t.policy_loss.item<float>(), 0.0, 1e-6);
  // ratio [2, 1]: normalised adv [-1/sqrt2, 1/sqrt2] (unbiased std); sample 0 is clipped at 1.2
  // only where that lowers the objective: min(-0.707*2, -0.707*1.2) = -1.414.
  const LossTerms u =
      ppo_loss(torch::tensor({std::log(2.0f), 0.0f}), z, torch::tensor({1.0f, 3.0f}), z, z, z, c);
  EXPECT_NEAR(u.policy_loss.item<float>(), -(-std::sqrt(2.0) + 1 / std::sqrt(2.0)) / 2, 1e-5);
}

TEST(Gaussian, LogProbAndEntropy) {
  const torch::Tensor log_std = torch::zeros({2});
  const torch::Tensor mean = torch::zeros({1, 2});
  const double c = std::log(std::sqrt(2 * M_PI));
  EXPECT_NEAR(gaussian_log_prob(mean, mean, log_std).item<float>(), -2 * c, 1e-6);
  EXPECT_NEAR(gaussian_log_prob(torch::ones({1, 2}), mean, log_std).item<float>(), -1 - 2 * c,
              1e-6);
  EXPECT_NEAR(gaussian_entropy(log_std, 3)[2].item<float>(), 2 * (0.5 + c), 1e-6);
  const torch::Tensor ls = torch::tensor({std::log(2.0f), 0.0f});
  EXPECT_NEAR(gaussian_log_prob(torch::tensor({{2.0f, 0.0f}}), mean, ls).item<float>(),
              -0.5 - std::log(2.0) - 2 * c, 1e-6);
}

double ev(const std::vector<float>& values, const std::vector<float>& returns) {
  return nn::explained_variance(values.data(), returns.data(), static_cast<int>(values.size()));
}

TEST(ExplainedVariance, PerfectAndConstant) {
  EXPECT_NEAR(ev({1, 2, 3}, {1, 2, 3}), 1.0, 1e-12);
  EXPECT_NEAR(ev({0, 0, 0}, {1, 2, 3}), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(ev({1, 1}, {2, 2})));
}

}  // namespace
}  // namespace sinav::rl
