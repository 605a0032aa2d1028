// The fused PPO update (src/nn/ppo_update.cc) without libtorch: its thread split changes only
// rounding and is deterministic, and its gradient clip and Adam step follow torch's formulas.
#include "nn/ppo_update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "nn/nn_fixtures.h"

namespace sinav::nn {
namespace {

using test::random_vector;
using test::small_shape;

TEST(FusedPpo, TwoThreadsGiveTheSameGradientUpToRoundingAndAreDeterministic) {
  const ActorCritic net(small_shape(false));
  Rng rng(4);
  const int n = 32;
  const std::vector<float> p = net.initial_params(2, -1.0);
  const std::vector<float> obs = random_vector(rng, n * 30, 1.0);
  const std::vector<float> mask(n * 3, 1.0f);
  const std::vector<float> actions = random_vector(rng, 2 * n, 0.5);
  const std::vector<float> logp = random_vector(rng, n, 0.3);
  const std::vector<float> adv = random_vector(rng, n, 1.0);
  const std::vector<float> ret = random_vector(rng, n, 1.0);
  const std::vector<float> values(n, 0.0f);
  RolloutView v{n, 3, 10, obs.data(), mask.data(), actions.data(), logp.data(), adv.data(),
                ret.data(), values.data()};
  std::vector<int64_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  PpoConfig cfg;
  ThreadPool two(2);
  PpoUpdate serial(net, cfg, nullptr), parallel(net, cfg, &two);
  std::vector<float> g1(net.num_params()), g2(net.num_params()), g3(net.num_params());
  serial.minibatch_gradient(v, index.data(), n, p.data(), g1.data());
  parallel.minibatch_gradient(v, index.data(), n, p.data(), g2.data());
  parallel.minibatch_gradient(v, index.data(), n, p.data(), g3.data());
  EXPECT_EQ(g2, g3);  // bit for bit for a given thread count
  double diff = 0.0, norm = 0.0;
  for (size_t i = 0; i < g1.size(); ++i) {
    diff += (double(g1[i]) - g2[i]) * (double(g1[i]) - g2[i]);
    norm += double(g1[i]) * g1[i];
  }
  EXPECT_GT(norm, 0.0);
  EXPECT_LT(std::sqrt(diff), 1e-5 * std::sqrt(norm));
}

TEST(FusedPpo, ClipAndAdamFollowTorchsFormulas) {
  // One element, gradient 3 with max_grad_norm 0.5: clipped to 0.5 / (3 + 1e-6) * 3; the first
  // Adam step then moves the parameter by lr * sign (bias-corrected m / sqrt(v) = 1).
  PpoConfig cfg;
  AdamState adam;
  adam.exp_avg.assign(1, 0.0f);
  adam.exp_avg_sq.assign(1, 0.0f);
  const float grad = 3.0f;
  float param = 1.0f;
  const double norm = clip_and_adam_step(cfg, 1e-5, &grad, &param, &adam, nullptr);
  EXPECT_DOUBLE_EQ(norm, 3.0);
  EXPECT_NEAR(param, 1.0f - 3e-4f, 1e-7);
  EXPECT_EQ(adam.step, 1);
  EXPECT_NEAR(adam.exp_avg[0], 0.1 * 3.0 * 0.5 / (3.0 + 1e-6), 1e-7);
}

}  // namespace
}  // namespace sinav::nn
