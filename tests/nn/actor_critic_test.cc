// The fused actor-critic without libtorch (so it runs under the sanitizers too): its backward
// pass against central finite differences, padding rows, and the PPO update's thread split.
// tests/rl/fused_vs_torch_test.cc compares it with libtorch autograd to 1e-4.
#include "nn/actor_critic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "nn/ppo_update.h"
#include "sinav/rng.h"

namespace sinav::nn {
namespace {

NetShape small_shape(bool use_tanh) {
  NetShape s;
  s.rows = 3;
  s.row_size = 10;
  s.hidden = 4;
  s.policy_layers = {5};
  s.value_layers = {6, 3};
  s.tanh = use_tanh;
  return s;
}

std::vector<float> random_vector(Rng& rng, size_t n, double scale) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(scale * rng.normal());
  return v;
}

// L = sum(w_mean * mean) + sum(w_value * value) for fixed random weights.
double loss(const ActorCritic& net, const std::vector<float>& p, const std::vector<float>& obs,
            const std::vector<float>& mask, int batch, const std::vector<float>& wm,
            const std::vector<float>& wv) {
  Workspace ws;
  net.forward(p.data(), obs.data(), mask.data(), batch, &ws);
  double l = 0.0;
  for (size_t i = 0; i < ws.mean.size(); ++i) l += static_cast<double>(wm[i]) * ws.mean[i];
  for (size_t i = 0; i < ws.value.size(); ++i) l += static_cast<double>(wv[i]) * ws.value[i];
  return l;
}

void check_gradient(bool use_tanh) {
  const ActorCritic net(small_shape(use_tanh));
  Rng rng(5);
  const int batch = 4;
  std::vector<float> p = net.initial_params(3, -0.5);
  for (float& x : p) x += static_cast<float>(0.1 * rng.normal());  // biases off zero too
  const std::vector<float> obs = random_vector(rng, batch * 3 * 10, 1.0);
  std::vector<float> mask(batch * 3, 1.0f);
  mask[0] = 0.0f;  // one padding row in front of sample 0
  const std::vector<float> wm = random_vector(rng, batch * 2, 1.0);
  const std::vector<float> wv = random_vector(rng, batch, 1.0);

  Workspace ws;
  net.forward(p.data(), obs.data(), mask.data(), batch, &ws);
  std::vector<float> grad(net.num_params(), 0.0f);
  net.backward(p.data(), wm.data(), wv.data(), &ws, grad.data());

  const ParamLayout& layout = net.layout();
  for (const ParamTensor& t : layout.tensors) {
    if (t.name == "log_std") continue;  // the caller's (PPO's) gradient
    double diff = 0.0, norm = 0.0;
    for (size_t i = 0; i < t.size; ++i) {
      std::vector<float> hi = p, lo = p;
      const float h = 1e-2f;
      hi[t.offset + i] += h;
      lo[t.offset + i] -= h;
      const double fd = (loss(net, hi, obs, mask, batch, wm, wv) -
                         loss(net, lo, obs, mask, batch, wm, wv)) / (2.0 * h);
      diff += (fd - grad[t.offset + i]) * (fd - grad[t.offset + i]);
      norm += fd * fd;
    }
    // float32 forward passes and h = 1e-2: a few 1e-3 of rounding and curvature.
    EXPECT_LT(std::sqrt(diff), 2e-2 * std::sqrt(norm) + 1e-5) << t.name;
  }
}

TEST(FusedActorCritic, BackwardMatchesFiniteDifferencesRelu) { check_gradient(false); }
TEST(FusedActorCritic, BackwardMatchesFiniteDifferencesTanh) { check_gradient(true); }

TEST(FusedActorCritic, PaddingRowsWithGarbageChangeNothing) {
  NetShape s = small_shape(false);
  const ActorCritic three(s);
  s.rows = 5;
  const ActorCritic five(s);  // the same parameters: the layout does not depend on rows
  ASSERT_EQ(three.num_params(), five.num_params());
  Rng rng(9);
  const std::vector<float> p = three.initial_params(1, -1.0);
  const std::vector<float> obs3 = random_vector(rng, 2 * 3 * 10, 1.0);
  std::vector<float> obs5(2 * 5 * 10, 1e6f), mask5(2 * 5, 0.0f);
  for (int b = 0; b < 2; ++b) {
    std::copy_n(obs3.data() + b * 30, 30, obs5.data() + b * 50 + 20);
    for (int r = 2; r < 5; ++r) mask5[b * 5 + r] = 1.0f;
  }
  Workspace a, b;
  three.forward(p.data(), obs3.data(), nullptr, 2, &a);
  five.forward(p.data(), obs5.data(), mask5.data(), 2, &b);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(a.mean[i], b.mean[i]);
  for (int i = 0; i < 2; ++i) EXPECT_FLOAT_EQ(a.value[i], b.value[i]);
}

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
