// The matrix products of one PPO minibatch of the paper's network (the shapes src/nn calls, in
// its order: forward, the deltas, the weight gradients) on each sgemm library found at configure
// time: OpenBLAS (its kernels by OPENBLAS_CORETYPE), oneDNN (the one src/nn uses; capped by
// ONEDNN_MAX_CPU_ISA), BLIS and libxsmm when installed. Single-threaded. How src/nn's kernels
// were chosen (docs/ppo.md, "The kernels"); libxsmm's JIT has no kernel for a transposed B and
// hands those shapes to OpenBLAS.
#include <benchmark/benchmark.h>
#include <cblas.h>
#include <omp.h>
#include <oneapi/dnnl/dnnl.h>

#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#ifdef SINAV_BENCH_XSMM
#include <libxsmm.h>
#endif

extern "C" void openblas_set_num_threads(int num_threads);
extern "C" char* openblas_get_corename();

#ifdef SINAV_BENCH_BLIS
// bench/blis_gemm.cc (blis.h and OpenBLAS's cblas.h cannot share a file).
void blis_gemm(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b,
               int ldb, float beta, float* c, int ldc);
const char* blis_arch();
#endif

namespace {

struct Product {
  bool ta, tb;
  int m, n, k;
  float beta;
  int count;  // calls per minibatch
};

// src/nn's calls for a minibatch of B (actor_critic.cc; LSTM 64 over 7 rows of 88, [256, 256]).
std::vector<Product> minibatch_products(int B) {
  const int T = 7, F = 88, H = 64, G = 4 * H, W = 256, NF = H + 6;
  std::vector<Product> p{{false, true, T * B, G, F, 0, 1}, {false, true, B, G, H, 1, T}};
  for (int out : {2, 1}) {
    p.push_back({false, true, B, W, NF, 0, 1});
    p.push_back({false, true, B, W, W, 0, 1});
    p.push_back({false, true, B, out, W, 0, 1});
  }
  for (int out : {2, 1}) {
    p.push_back({false, false, B, W, out, 0, 1});
    p.push_back({false, false, B, W, W, 0, 1});
    p.push_back({false, false, B, NF, W, 1, 1});
  }
  p.push_back({false, false, B, H, G, 0, T - 1});
  for (int out : {2, 1}) {
    p.push_back({true, false, out, W, B, 0, 1});
    p.push_back({true, false, W, W, B, 0, 1});
    p.push_back({true, false, W, NF, B, 0, 1});
  }
  p.push_back({true, false, G, F, T * B, 0, 1});
  p.push_back({true, false, G, H, T * B, 0, 1});
  return p;
}

using Gemm = void (*)(bool, bool, int, int, int, const float*, int, const float*, int, float,
                      float*, int);

void openblas(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b,
              int ldb, float beta, float* c, int ldc) {
  cblas_sgemm(CblasRowMajor, ta ? CblasTrans : CblasNoTrans, tb ? CblasTrans : CblasNoTrans, m, n,
              k, 1.0f, a, lda, b, ldb, beta, c, ldc);
}

void onednn(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b, int ldb,
            float beta, float* c, int ldc) {
  dnnl_sgemm(ta ? 'T' : 'N', tb ? 'T' : 'N', m, n, k, 1.0f, a, lda, b, ldb, beta, c, ldc);
}

#ifdef SINAV_BENCH_XSMM
// Column-major: C^T = op(B)^T op(A)^T, so B goes first. One JIT kernel per shape.
void xsmm(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b, int ldb,
          float beta, float* c, int ldc) {
  static std::map<std::tuple<bool, bool, int, int, int, float>, libxsmm_smmfunction> kernels;
  const auto key = std::make_tuple(ta, tb, m, n, k, beta);
  auto it = kernels.find(key);
  if (it == kernels.end()) {
    const int flags = (tb ? LIBXSMM_GEMM_FLAG_TRANS_A : 0) | (ta ? LIBXSMM_GEMM_FLAG_TRANS_B : 0);
    const libxsmm_blasint lda_x = ldb, ldb_x = lda, ldc_x = ldc;
    const float alpha = 1.0f;
    it = kernels
             .emplace(key, libxsmm_smmdispatch(n, m, k, &lda_x, &ldb_x, &ldc_x, &alpha, &beta,
                                               &flags, nullptr))
             .first;
  }
  if (it->second != nullptr) {
    it->second(b, a, c);
  } else {
    openblas(ta, tb, m, n, k, a, lda, b, ldb, beta, c, ldc);
  }
}
#endif

void BM_MinibatchProducts(benchmark::State& state, Gemm gemm, std::string label) {
  const int batch = static_cast<int>(state.range(0));
  const std::vector<Product> products = minibatch_products(batch);
  std::mt19937 rng(1);
  std::normal_distribution<float> normal;
  std::vector<float> a(1 << 19), b(1 << 19), c(1 << 19);
  for (std::vector<float>* v : {&a, &b, &c}) {
    for (float& x : *v) x = 0.1f * normal(rng);
  }
  double flops = 0.0;
  for (const Product& p : products) flops += 2.0 * p.m * p.n * p.k * p.count;
  for (auto _ : state) {
    for (const Product& p : products) {
      for (int i = 0; i < p.count; ++i) {
        gemm(p.ta, p.tb, p.m, p.n, p.k, a.data(), p.ta ? p.m : p.k, b.data(), p.tb ? p.k : p.n,
             p.beta, c.data(), p.n);
      }
    }
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(label);
}

void BM_Sgemm2048x256x256(benchmark::State& state, Gemm gemm, std::string label) {
  const int m = 2048, n = 256, k = 256;
  std::vector<float> a(m * k, 0.5f), b(k * n, 0.25f), c(m * n);
  for (auto _ : state) {
    gemm(false, state.range(0) != 0, m, n, k, a.data(), k, b.data(), n, 0.0f, c.data(), n);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * m * n * k * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(label);
}

void register_library(const std::string& name, Gemm gemm, const std::string& label) {
  benchmark::RegisterBenchmark(("BM_MinibatchProducts/" + name).c_str(), BM_MinibatchProducts, gemm,
                               label)
      ->Arg(64)
      ->Arg(32)
      ->Arg(16)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("BM_Sgemm2048x256x256/" + name).c_str(), BM_Sgemm2048x256x256, gemm,
                               label)
      ->Arg(0)
      ->Arg(1)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  openblas_set_num_threads(1);
  omp_set_num_threads(1);  // oneDNN's and BLIS's OpenMP teams
  register_library("openblas", openblas, std::string("OpenBLAS ") + openblas_get_corename());
  register_library("onednn", onednn, "oneDNN");
#ifdef SINAV_BENCH_BLIS
  register_library("blis", blis_gemm, std::string("BLIS ") + blis_arch());
#endif
#ifdef SINAV_BENCH_XSMM
  libxsmm_init();
  register_library("libxsmm", xsmm, std::string("libxsmm ") + libxsmm_get_target_arch());
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
