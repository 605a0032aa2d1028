#include "nn/gemm.h"

#include <omp.h>
#include <oneapi/dnnl/dnnl.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/asan_interface.h>
#endif

#include "nn/isa.h"
#include "sinav/base/signals_held.h"

namespace sinav::nn {
namespace {

dnnl_cpu_isa_t dnnl_cap(Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      return dnnl_cpu_isa_all;
    case Isa::kAvx2:
      return dnnl_cpu_isa_avx2;
    case Isa::kBaseline:
      return dnnl_cpu_isa_sse41;
  }
  return dnnl_cpu_isa_all;
}

}  // namespace

void configure_gemm() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Isa isa = active_isa();
    // oneDNN refuses a cap once it has made a kernel (libtorch shares the library): then the
    // path asked for cannot be honoured, and saying so beats a silently different one.
    if (isa != detected_isa() && dnnl_set_max_cpu_isa(dnnl_cap(isa)) != dnnl_success) {
      throw std::runtime_error(std::string("SINAV_NN_ISA=") + isa_name(isa) +
                               ": oneDNN had made its kernels already");
    }
  });
  // sinav splits work over its own threads; oneDNN's OpenMP team would only spin against them.
  thread_local bool single = false;
  if (!single) {
    omp_set_num_threads(1);
    single = true;
  }
}

namespace {
// The cap once more when the program loads, before libtorch (which shares oneDNN) can make a
// kernel; an error (a bad SINAV_NN_ISA) is raised again by the first product.
const bool kConfiguredAtLoad = [] {
  try {
    configure_gemm();
  } catch (const std::exception&) {
  }
  return true;
}();
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
namespace {
// oneDNN is not instrumented, so AddressSanitizer would not see a product reach past its arrays:
// in that build every product checks the extents of A, B and C (row-major, op() as asked) first.
void check_extent(const char* name, const void* p, size_t rows, size_t cols, size_t ld) {
  if (rows == 0 || cols == 0) return;
  const size_t bytes = ((rows - 1) * ld + cols) * sizeof(float);
  void* bad = __asan_region_is_poisoned(const_cast<void*>(p), bytes);
  if (bad == nullptr) return;
  std::fprintf(stderr, "nn::gemm: %s (%zu x %zu, ld %zu) reaches past its array at byte %td\n",
               name, rows, cols, ld, static_cast<const char*>(bad) - static_cast<const char*>(p));
  __asan_describe_address(bad);
  std::abort();
}
}  // namespace
#endif

void gemm(bool trans_a, bool trans_b, int m, int n, int k, float alpha, const float* a, int lda,
          const float* b, int ldb, float beta, float* c, int ldc) {
  if (m == 0 || n == 0) return;
#if defined(__SANITIZE_ADDRESS__)
  check_extent("A", a, trans_a ? k : m, trans_a ? m : k, lda);
  check_extent("B", b, trans_b ? n : k, trans_b ? k : n, ldb);
  check_extent("C", c, m, n, ldc);
#endif
  configure_gemm();
  const SignalsHeld held;  // oneDNN 2.6's kernels must not take a signal (base/signals_held.h)
  const dnnl_status_t s = dnnl_sgemm(trans_a ? 'T' : 'N', trans_b ? 'T' : 'N', m, n, k, alpha, a,
                                     lda, b, ldb, beta, c, ldc);
  if (s != dnnl_success) {
    throw std::runtime_error("nn::gemm: oneDNN sgemm failed (" + std::to_string(m) + " x " +
                             std::to_string(n) + " x " + std::to_string(k) + ")");
  }
}

}  // namespace sinav::nn
