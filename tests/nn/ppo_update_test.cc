// The fused PPO update (src/nn/ppo_update.cc) without libtorch: its thread split changes only
// rounding and is deterministic, and its gradient clip and Adam step follow torch's formulas.
#include "nn/ppo_update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "nn/nn_fixtures.h"

namespace sinav::nn {
namespace {

using test::random_vector;
using test::small_shape;

// On the paper's network and minibatch (64 samples): the shapes whose bits the kernels may or
// may not keep when the samples are cut into ranges.
TEST(FusedPpo, TwoThreadsGiveTheSameGradientUpToRoundingAndAreDeterministic) {
  const NetShape shape;
  const ActorCritic net(shape);
  Rng rng(4);
  const int n = 64, rows = shape.rows, row_size = shape.row_size;
  const std::vector<float> p = net.initial_params(2, -1.0);
  const std::vector<float> obs = random_vector(rng, static_cast<size_t>(n) * rows * row_size, 1.0);
  const std::vector<float> mask(n * rows, 1.0f);
  const std::vector<float> actions = random_vector(rng, 2 * n, 0.5);
  const std::vector<float> logp = random_vector(rng, n, 0.3);
  const std::vector<float> adv = random_vector(rng, n, 1.0);
  const std::vector<float> ret = random_vector(rng, n, 1.0);
  const std::vector<float> values(n, 0.0f);
  RolloutView v{n,           rows,       row_size,   obs.data(),   mask.data(), actions.data(),
                logp.data(), adv.data(), ret.data(), values.data()};
  std::vector<int64_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  PpoConfig cfg;
  ThreadPool two(2);
  PpoUpdate serial(net, cfg, nullptr), parallel(net, cfg, &two);
  std::vector<float> g1(net.num_params()), g2(net.num_params());
  serial.minibatch_gradient(v, index.data(), n, p.data(), g1.data());
  parallel.minibatch_gradient(v, index.data(), n, p.data(), g2.data());
  // Bit for bit for a given thread count: the first two calls share their items between the
  // threads, the next two run on the calling thread (ShareSite: shared until that is timed, then
  // solo until that is), as one range of samples only where that gives the same bits (on the
  // AVX2 path of oneDNN it does not: this fails there if a solo call takes one range anyway).
  for (int call = 1; call < 6; ++call) {
    std::vector<float> again(net.num_params());
    parallel.minibatch_gradient(v, index.data(), n, p.data(), again.data());
    ASSERT_EQ(std::memcmp(again.data(), g2.data(), g2.size() * sizeof(float)), 0) << call;
  }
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

TEST(FusedPpo, TheAuxLossIsTheMeanSquaredErrorOverRealRowsWithItsGradient) {
  NetShape shape = small_shape(true);
  shape.aux_head = true;
  const ActorCritic net(shape);
  Rng rng(6);
  const int n = 8;
  const std::vector<float> p = random_vector(rng, net.num_params(), 0.3);
  const std::vector<float> obs = random_vector(rng, n * 30, 1.0);
  std::vector<float> mask(n * 3, 1.0f);
  mask[0] = mask[3] = 0.0f;  // padding rows carry no target
  std::vector<float> targets = random_vector(rng, n * 3, 0.3);
  targets[0] = 1e6f;  // a padding row's target must be ignored
  const std::vector<float> actions = random_vector(rng, 2 * n, 0.5);
  const std::vector<float> logp = random_vector(rng, n, 0.3);
  const std::vector<float> adv = random_vector(rng, n, 1.0);
  const std::vector<float> ret = random_vector(rng, n, 1.0);
  const std::vector<float> values(n, 0.0f);
  RolloutView v{n, 3, 10, obs.data(), mask.data(), actions.data(), logp.data(), adv.data(),
                ret.data(), values.data(), targets.data()};
  std::vector<int64_t> index(n);
  std::iota(index.begin(), index.end(), 0);
  // The loss, from the network's own predictions.
  auto mse = [&](const std::vector<float>& params) {
    Workspace ws;
    net.forward(params.data(), obs.data(), mask.data(), n, &ws);
    double sum = 0.0;
    int count = 0;
    for (int k = 0; k < n; ++k) {
      for (int t = 0; t < 3; ++t) {
        if (mask[k * 3 + t] < 0.5f) continue;
        const double e = ws.aux[t * n + k] - targets[k * 3 + t];
        sum += e * e;
        ++count;
      }
    }
    return sum / count;
  };
  PpoConfig one, two;
  one.aux_r_prox = 1.0;
  two.aux_r_prox = 2.0;
  std::vector<float> g1(net.num_params()), g2(net.num_params());
  PpoUpdate u1(net, one, nullptr), u2(net, two, nullptr);
  const UpdateStats s = u1.minibatch_gradient(v, index.data(), n, p.data(), g1.data());
  u2.minibatch_gradient(v, index.data(), n, p.data(), g2.data());
  EXPECT_NEAR(s.aux_loss, mse(p), 1e-6);
  // Doubling the coefficient adds the aux loss's gradient once: compare it with differences.
  const ParamLayout& l = net.layout();
  for (int index_of : {l.aux_w, l.aux_b, l.w_ih, l.w_hh}) {
    const ParamTensor& t = l.tensors[index_of];
    for (size_t i = 0; i < t.size; i += 7) {
      std::vector<float> hi = p, lo = p;
      hi[t.offset + i] += 1e-2f;
      lo[t.offset + i] -= 1e-2f;
      const double fd = (mse(hi) - mse(lo)) / 2e-2;
      EXPECT_NEAR(g2[t.offset + i] - g1[t.offset + i], fd, 2e-3 + 2e-2 * std::fabs(fd))
          << t.name << "[" << i << "]";
    }
  }
  v.targets = nullptr;
  EXPECT_THROW(u1.minibatch_gradient(v, index.data(), n, p.data(), g1.data()),
               std::invalid_argument);
}

}  // namespace
}  // namespace sinav::nn
