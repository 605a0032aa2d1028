// A model.pt's action for one observation, as `sinav eval` asks for it: the fused runner (the
// default) against the file's TorchScript (the reference), on the circle crossing's 7 real rows
// and on a recorded scene's 95 rows of which the last 8 are people (docs/ppo.md, "Inference").
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "rl/policy.h"
#include "sinav/base/rng.h"
#include "sinav/rl/policy_file.h"

namespace sinav {
namespace {

const std::string& model_path() {
  static const std::string path = [] {
    torch::manual_seed(3);
    rl::ActorCritic model(PolicyConfig{}, PolicyModelInfo{}.row_size);
    const std::string p = "/tmp/sinav_bench_inference.pt";
    rl::export_torchscript(model, PolicyModelInfo{}, p);
    return p;
  }();
  return path;
}

// range(0): 0 fused, 1 TorchScript; range(1): rows; range(2): real rows (the last ones).
void BM_ModelAction(benchmark::State& state) {
  const auto inference =
      state.range(0) == 0 ? PolicyInference::kFused : PolicyInference::kTorchScript;
  const int rows = static_cast<int>(state.range(1)), real = static_cast<int>(state.range(2));
  std::unique_ptr<PolicyRunner> runner = load_policy_runner(model_path(), inference);
  const int F = runner->row_size();
  Rng rng(4);
  std::vector<float> obs(static_cast<size_t>(rows) * F);
  for (float& v : obs) v = static_cast<float>(rng.uniform(-1.0, 1.0));
  std::vector<float> mask(rows, 0.0f);
  for (int t = rows - real; t < rows; ++t) mask[t] = 1.0f;
  float action[2];
  for (auto _ : state) {
    runner->act(obs.data(), mask.data(), 1, rows, action);
    benchmark::DoNotOptimize(action);
  }
  state.SetLabel(runner->inference());
}
BENCHMARK(BM_ModelAction)
    ->ArgNames({"torchscript", "rows", "real"})
    ->Args({0, 7, 7})
    ->Args({1, 7, 7})
    ->Args({0, 95, 8})
    ->Args({1, 95, 8})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sinav

BENCHMARK_MAIN();
