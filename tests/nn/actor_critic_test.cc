// The fused actor-critic without libtorch (so it runs under the sanitizers too): its backward
// pass against central finite differences and padding rows (the PPO update: ppo_update_test.cc).
// tests/rl/fused_vs_torch_test.cc compares it with libtorch autograd to 1e-4.
#include "nn/actor_critic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "nn/inference_weights.h"
#include "nn/nn_fixtures.h"
#include "sinav/base/rng.h"

namespace sinav::nn {
namespace {

using test::random_vector;
using test::small_shape;

// L = sum(w_mean * mean) + sum(w_value * value) (+ sum(w_aux * aux) with the aux head) for
// fixed random weights.
double loss(const ActorCritic& net, const std::vector<float>& p, const std::vector<float>& obs,
            const std::vector<float>& mask, int batch, const std::vector<float>& wm,
            const std::vector<float>& wv, const std::vector<float>& wa) {
  Workspace ws;
  net.forward(p.data(), obs.data(), mask.data(), batch, &ws);
  double l = 0.0;
  for (size_t i = 0; i < ws.mean.size(); ++i) l += static_cast<double>(wm[i]) * ws.mean[i];
  for (size_t i = 0; i < ws.value.size(); ++i) l += static_cast<double>(wv[i]) * ws.value[i];
  for (size_t i = 0; i < ws.aux.size(); ++i) l += static_cast<double>(wa[i]) * ws.aux[i];
  return l;
}

void check_gradient(bool use_tanh, bool aux_head = false) {
  NetShape shape = small_shape(use_tanh);
  shape.aux_head = aux_head;
  const ActorCritic net(shape);
  Rng rng(5);
  const int batch = 4;
  std::vector<float> p = net.initial_params(3, -0.5);
  for (float& x : p) x += static_cast<float>(0.1 * rng.normal());  // biases off zero too
  const std::vector<float> obs = random_vector(rng, batch * 3 * 10, 1.0);
  std::vector<float> mask(batch * 3, 1.0f);
  mask[0] = 0.0f;  // one padding row in front of sample 0
  const std::vector<float> wm = random_vector(rng, batch * 2, 1.0);
  const std::vector<float> wv = random_vector(rng, batch, 1.0);
  std::vector<float> wa = random_vector(rng, aux_head ? batch * 3 : 0, 1.0);
  if (aux_head) wa[0] = 0.0f;  // the padding row has no target

  Workspace ws;
  net.forward(p.data(), obs.data(), mask.data(), batch, &ws);
  std::vector<float> grad(net.num_params(), 0.0f);
  net.backward(p.data(), wm.data(), wv.data(), &ws, grad.data(), aux_head ? wa.data() : nullptr);

  const ParamLayout& layout = net.layout();
  for (const ParamTensor& t : layout.tensors) {
    if (t.name == "log_std") continue;  // the caller's (PPO's) gradient
    double diff = 0.0, norm = 0.0;
    for (size_t i = 0; i < t.size; ++i) {
      std::vector<float> hi = p, lo = p;
      const float h = 1e-2f;
      hi[t.offset + i] += h;
      lo[t.offset + i] -= h;
      const double fd = (loss(net, hi, obs, mask, batch, wm, wv, wa) -
                         loss(net, lo, obs, mask, batch, wm, wv, wa)) / (2.0 * h);
      diff += (fd - grad[t.offset + i]) * (fd - grad[t.offset + i]);
      norm += fd * fd;
    }
    // float32 forward passes and h = 1e-2: a few 1e-3 of rounding and curvature.
    EXPECT_LT(std::sqrt(diff), 2e-2 * std::sqrt(norm) + 1e-5) << t.name;
  }
}

TEST(FusedActorCritic, BackwardMatchesFiniteDifferencesRelu) { check_gradient(false); }
TEST(FusedActorCritic, BackwardMatchesFiniteDifferencesTanh) { check_gradient(true); }
// tanh: with the aux head's draws the ReLU net's random inputs put a value unit within h of its
// kink, where central differences are off by construction.
TEST(FusedActorCritic, BackwardWithTheAuxHeadMatchesFiniteDifferences) {
  check_gradient(true, true);
}

TEST(FusedActorCritic, TheAuxHeadComesAfterThePolicyAndLeavesItAsItIs) {
  NetShape s = small_shape(false);
  const ActorCritic plain(s);
  s.aux_head = true;
  const ActorCritic with_aux(s);
  const ParamLayout& l = with_aux.layout();
  EXPECT_EQ(l.policy_total, plain.num_params());
  EXPECT_EQ(l.tensors[l.aux_w].offset, plain.num_params());
  EXPECT_EQ(with_aux.num_params(), plain.num_params() + s.hidden + 1);
  Rng rng(4);
  std::vector<float> p = random_vector(rng, with_aux.num_params(), 0.3);
  const std::vector<float> obs = random_vector(rng, 2 * 3 * 10, 1.0);
  Workspace a, b;
  plain.forward(p.data(), obs.data(), nullptr, 2, &a);
  with_aux.forward(p.data(), obs.data(), nullptr, 2, &b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.mean[i], b.mean[i]);
  ASSERT_EQ(b.aux.size(), 6u);  // (rows, batch)
  // The prediction of row t reads the state after it: w . h[t + 1] + bias.
  const float* w = p.data() + l.tensors[l.aux_w].offset;
  for (int t = 0; t < 3; ++t) {
    for (int k = 0; k < 2; ++k) {
      double expected = p[l.tensors[l.aux_b].offset];
      for (int j = 0; j < s.hidden; ++j) {
        expected += w[j] * b.h[(static_cast<size_t>(t + 1) * 2 + k) * s.hidden + j];
      }
      EXPECT_NEAR(b.aux[t * 2 + k], expected, 1e-5) << t << " " << k;
    }
  }
}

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

// The split that the threads share: forward_rows and backward_rows on ranges of samples taken in
// any order, then the weight-gradient pieces in any order, give forward's and backward's results.
TEST(FusedActorCritic, RangesAndPiecesInAnyOrderGiveTheWholeBatchsPasses) {
  NetShape shape = small_shape(true);
  shape.aux_head = true;
  const ActorCritic net(shape);
  Rng rng(6);
  const int batch = 7;
  const std::vector<float> p = random_vector(rng, net.num_params(), 0.3);
  const std::vector<float> obs = random_vector(rng, batch * 3 * 10, 1.0);
  std::vector<float> mask(batch * 3, 1.0f);
  mask[3] = mask[3 * 5] = mask[3 * 5 + 1] = 0.0f;  // padding in front of samples 1 and 5
  const std::vector<float> dm = random_vector(rng, batch * 2, 1.0);
  const std::vector<float> dv = random_vector(rng, batch, 1.0);
  const std::vector<float> da = random_vector(rng, batch * 3, 1.0);
  Workspace whole;
  net.forward(p.data(), obs.data(), mask.data(), batch, &whole);
  std::vector<float> expected(net.num_params(), 0.0f);
  net.backward(p.data(), dm.data(), dv.data(), &whole, expected.data(), da.data());

  Workspace split;
  split.resize(shape, batch);
  const int ranges[][2] = {{5, 7}, {0, 2}, {2, 5}};
  for (const auto& r : ranges)
    net.forward_rows(p.data(), obs.data(), mask.data(), r[0], r[1], &split);
  for (int i = 0; i < batch * 2; ++i) EXPECT_NEAR(split.mean[i], whole.mean[i], 1e-6) << i;
  for (int i = 0; i < batch; ++i) EXPECT_NEAR(split.value[i], whole.value[i], 1e-6) << i;
  for (int i = 0; i < batch * 3; ++i) EXPECT_NEAR(split.aux[i], whole.aux[i], 1e-6) << i;
  for (const auto& r : ranges) {
    net.backward_rows(p.data(), dm.data(), dv.data(), da.data(), r[0], r[1], &split);
  }
  std::vector<float> grad(net.num_params(), std::nanf(""));  // every piece writes over it
  ASSERT_GT(net.weight_pieces(), 1);
  for (int piece = net.weight_pieces() - 1; piece >= 0; --piece) {
    net.weight_gradient(piece, split, grad.data(), /*accumulate=*/false);
  }
  const ParamLayout& layout = net.layout();
  for (const ParamTensor& t : layout.tensors) {
    if (t.name == "log_std") continue;  // the caller's
    for (size_t i = 0; i < t.size; ++i) {
      ASSERT_NEAR(grad[t.offset + i], expected[t.offset + i],
                  1e-5 * (1.0 + std::fabs(expected[t.offset + i])))
          << t.name << " " << i;
    }
  }
}

// The rollout's and the evaluator's forwards read the weights transposed where that keeps the
// bits: InferenceWeights gives the weights' own layout's bits at every batch size, on every
// kernel path (nn_tests_avx2 and _baseline run this too; at 1 and 5 rows oneDNN's bits differ
// between the layouts, so a check that let them through fails here), and the transposed
// weights give the same outputs up to rounding.
TEST(FusedActorCritic, InferenceWeightsGiveTheOwnLayoutsBits) {
  for (const bool paper : {false, true}) {
    NetShape shape = paper ? NetShape{} : small_shape(true);
    shape.aux_head = true;
    const ActorCritic net(shape);
    Rng rng(9);
    const std::vector<float> p = random_vector(rng, net.num_params(), 0.3);
    std::vector<float> t(net.num_params());
    net.transpose_weights(p.data(), t.data());
    EXPECT_NE(t, p);
    InferenceWeights weights;
    weights.set(net, p.data());
    for (int round = 0; round < 2; ++round) {  // the check, then its verdict
      for (const int batch : {1, 5, 16}) {
        const size_t row_values = static_cast<size_t>(shape.rows) * shape.row_size;
        const std::vector<float> obs = random_vector(rng, batch * row_values, 1.0);
        std::vector<float> mask(static_cast<size_t>(batch) * shape.rows, 1.0f);
        mask[0] = 0.0f;  // padding in front of sample 0
        Workspace own, inference, transposed;
        net.forward(p.data(), obs.data(), mask.data(), batch, &own);
        weights.forward(obs.data(), mask.data(), batch, &inference, true);
        net.forward(p.data(), obs.data(), mask.data(), batch, &transposed, true, t.data());
        const auto same = [](const std::vector<float>& a, const std::vector<float>& b) {
          return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * 4) == 0;
        };
        EXPECT_TRUE(same(own.mean, inference.mean)) << paper << " " << batch;
        EXPECT_TRUE(same(own.value, inference.value)) << paper << " " << batch;
        for (size_t i = 0; i < own.mean.size(); ++i) {
          ASSERT_NEAR(transposed.mean[i], own.mean[i], 1e-5) << paper << " " << batch;
        }
        for (size_t i = 0; i < own.value.size(); ++i) {
          ASSERT_NEAR(transposed.value[i], own.value[i], 1e-5) << paper << " " << batch;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sinav::nn
