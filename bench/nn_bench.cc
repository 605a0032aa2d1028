// The fused actor-critic (src/nn) on the paper's network (LSTM 64 over 7 rows of 88, two
// [256, 256] heads): inference at the rollout's batch (16 envs), one PPO minibatch (64 samples)
// forward + backward on 1 and 2 threads, and the Adam step. docs/ppo.md has the table.
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "nn/actor_critic.h"
#include "nn/ppo_update.h"
#include "sinav/base/rng.h"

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

void BM_Inference(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  Fixture f(batch);
  Workspace ws;
  for (auto _ : state) {
    f.net.forward(f.params.data(), f.obs.data(), f.mask.data(), batch, &ws);
    benchmark::DoNotOptimize(ws.mean.data());
  }
}
BENCHMARK(BM_Inference)->Arg(8)->Arg(16)->Arg(64)->Unit(benchmark::kMicrosecond);

void BM_MinibatchGradient64(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  Fixture f(64);
  ThreadPool pool(threads);
  PpoConfig cfg;
  PpoUpdate update(f.net, cfg, &pool);
  std::vector<int64_t> index(64);
  std::iota(index.begin(), index.end(), 0);
  std::vector<float> grad(f.net.num_params());
  for (auto _ : state) {
    update.minibatch_gradient(f.view, index.data(), 64, f.params.data(), grad.data());
    benchmark::DoNotOptimize(grad.data());
  }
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
  for (auto _ : state) {
    clip_and_adam_step(cfg, 1e-5, grad.data(), f.params.data(), &adam, &pool);
    benchmark::DoNotOptimize(f.params.data());
  }
}
BENCHMARK(BM_ClipAndAdamStep)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace sinav::nn

BENCHMARK_MAIN();
