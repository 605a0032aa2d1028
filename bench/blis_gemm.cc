// BLIS's sgemm for bench/gemm_candidates_bench.cc. BLIS exports the same cblas_sgemm and sgemm_
// as OpenBLAS, so it is opened with dlopen(RTLD_LOCAL) rather than linked: linked, whichever
// library came first would answer both benchmarks (and libxsmm's fallback).
#include <blis.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace {

struct Blis {
  decltype(&bli_sgemm) sgemm = nullptr;
  decltype(&bli_arch_query_id) arch_id = nullptr;
  decltype(&bli_arch_string) arch_string = nullptr;
  Blis() {
    void* lib = dlopen(SINAV_BENCH_BLIS_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (lib == nullptr) throw std::runtime_error(std::string("cannot open BLIS: ") + dlerror());
    sgemm = reinterpret_cast<decltype(sgemm)>(dlsym(lib, "bli_sgemm"));
    arch_id = reinterpret_cast<decltype(arch_id)>(dlsym(lib, "bli_arch_query_id"));
    arch_string = reinterpret_cast<decltype(arch_string)>(dlsym(lib, "bli_arch_string"));
    if (sgemm == nullptr || arch_id == nullptr || arch_string == nullptr) {
      throw std::runtime_error("BLIS lacks bli_sgemm or bli_arch_*");
    }
  }
};

const Blis& blis() {
  static const Blis b;
  return b;
}

}  // namespace

void blis_gemm(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b,
               int ldb, float beta, float* c, int ldc) {
  float alpha = 1.0f;
  blis().sgemm(ta ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE, tb ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE, m,
               n, k, &alpha, const_cast<float*>(a), lda, 1, const_cast<float*>(b), ldb, 1, &beta, c,
               ldc, 1);
}

const char* blis_arch() { return blis().arch_string(blis().arch_id()); }
