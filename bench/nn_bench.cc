// The fused actor-critic (src/nn) on the paper's network (LSTM 64 over 7 rows of 88, two
// [256, 256] heads): inference at the rollout's batch (16 envs), one PPO minibatch (64 samples)
// forward + backward on 1 and 2 threads, the Adam step, and a large sgemm on the same kernels as
// the machine's reference rate (GFLOP/s counters). SINAV_NN_ISA=avx2 or baseline runs the
// narrower paths. docs/ppo.md has the table.
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "nn/actor_critic.h"
#include "nn/gemm.h"
#include "nn/inference_weights.h"
#include "nn/isa.h"
#include "nn/ppo_update.h"
#include "sinav/base/rng.h"
#include "sinav/base/signals_held.h"

namespace sinav::nn {
namespace {

struct Fixture {
  explicit Fixture(int n) : net(NetShape{}), params(net.initial_params(1, -1.0)) {
    Rng rng(2);
    const NetShape& s = net.shape();
    auto fill = [&](std::vector<float>* v, size_t size, double scale) {
      v->resize(size);
      for (float& x : *v) x = static_cast<float>(scale * rng.normal());
    };
    fill(&obs, static_cast<size_t>(n) * s.rows * s.row_size, 2.0);
    mask.assign(static_cast<size_t>(n) * s.rows, 1.0f);
    fill(&actions, 2 * static_cast<size_t>(n), 0.5);
    fill(&log_probs, n, 0.3);
    fill(&advantages, n, 1.0);
    fill(&returns, n, 1.0);
    values.assign(n, 0.0f);
    view.size = n;
    view.rows = s.rows;
    view.row_size = s.row_size;
    view.obs = obs.data();
    view.mask = mask.data();
    view.actions = actions.data();
    view.log_probs = log_probs.data();
    view.advantages = advantages.data();
    view.returns = returns.data();
    view.values = values.data();
  }
  ActorCritic net;
  std::vector<float> params, obs, mask, actions, log_probs, advantages, returns, values;
  RolloutView view;
};

// Multiply-adds x 2 of one sample's forward pass (with the value head) and of its backward
// (the products of the deltas and of the weight gradients; the input rows get no gradient).
double forward_flops(const NetShape& s) {
  double f = 2.0 * s.rows * 4 * s.hidden * (s.row_size + s.hidden);
  for (const std::vector<int>* head : {&s.policy_layers, &s.value_layers}) {
    int in = s.features();
    for (int w : *head) {
      f += 2.0 * in * w;
      in = w;
    }
    f += 2.0 * in * (head == &s.policy_layers ? kActionSize : 1);
  }
  return f;
}
double backward_flops(const NetShape& s) {
  const double lstm_input = 2.0 * s.rows * 4 * s.hidden * s.row_size;
  // Every product twice (delta and weight gradient) but the input projection's delta, and the
  // first step's recurrent delta, which is not needed.
  return 2.0 * forward_flops(s) - lstm_input - 2.0 * 4 * s.hidden * s.hidden;
}

void flops_counter(benchmark::State& state, double flops_per_iteration) {
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops_per_iteration * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(describe_kernels());
}

void BM_Inference(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  Fixture f(batch);
  Workspace ws;
  const SignalsHeld held;  // as the trainer holds them around its loop
  for (auto _ : state) {
    f.net.forward(f.params.data(), f.obs.data(), f.mask.data(), batch, &ws);
    benchmark::DoNotOptimize(ws.mean.data());
  }
  flops_counter(state, batch * forward_flops(f.net.shape()));
}
BENCHMARK(BM_Inference)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);

// As the training rollout runs it: from the weights as nn::InferenceWeights lays them out
// (transposed where that keeps the bits: 16 rows here, not 8).
void BM_InferenceRollout(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  Fixture f(batch);
  Workspace ws;
  InferenceWeights weights;
  weights.set(f.net, f.params.data());
  const SignalsHeld held;
  for (auto _ : state) {
    weights.forward(f.obs.data(), f.mask.data(), batch, &ws, /*with_value=*/true);
    benchmark::DoNotOptimize(ws.mean.data());
  }
  flops_counter(state, batch * forward_flops(f.net.shape()));
}
BENCHMARK(BM_InferenceRollout)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);

void BM_MinibatchGradient64(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  Fixture f(64);
  ThreadPool pool(threads);
  PpoConfig cfg;
  PpoUpdate update(f.net, cfg, &pool);
  std::vector<int64_t> index(64);
  std::iota(index.begin(), index.end(), 0);
  std::vector<float> grad(f.net.num_params());
  const SignalsHeld held;  // as the trainer holds them around its loop
  for (auto _ : state) {
    update.minibatch_gradient(f.view, index.data(), 64, f.params.data(), grad.data());
    benchmark::DoNotOptimize(grad.data());
  }
  flops_counter(state, 64 * (forward_flops(f.net.shape()) + backward_flops(f.net.shape())));
}
BENCHMARK(BM_MinibatchGradient64)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_ClipAndAdamStep(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  ThreadPool pool(threads);
  Fixture f(1);
  AdamState adam;
  adam.exp_avg.assign(f.net.num_params(), 0.0f);
  adam.exp_avg_sq.assign(f.net.num_params(), 0.0f);
  std::vector<float> grad(f.net.num_params(), 1e-3f);
  PpoConfig cfg;
  const SignalsHeld held;  // as the trainer holds them around its loop
  for (auto _ : state) {
    clip_and_adam_step(cfg, 1e-5, grad.data(), f.params.data(), &adam, &pool);
    benchmark::DoNotOptimize(f.params.data());
  }
}
BENCHMARK(BM_ClipAndAdamStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The reference: a product large enough for the kernels' peak (2048 x 256 x 256).
void BM_Sgemm2048x256x256(benchmark::State& state) {
  const int m = 2048, n = 256, k = 256;
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f);
  std::vector<float> c(static_cast<size_t>(m) * n);
  const SignalsHeld held;  // as the trainer holds them around its loop
  for (auto _ : state) {
    gemm(false, state.range(0) != 0, m, n, k, 1.0f, a.data(), k, b.data(), n, 0.0f, c.data(), n);
    benchmark::DoNotOptimize(c.data());
  }
  flops_counter(state, 2.0 * m * n * k);
}
BENCHMARK(BM_Sgemm2048x256x256)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sinav::nn

BENCHMARK_MAIN();
