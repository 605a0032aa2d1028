// The matrix product of the fused network: oneDNN's sgemm, whose JIT kernels are made for the
// CPU it runs on (AVX-512, AVX2 or SSE4.1, capped at nn::active_isa()). Chosen over OpenBLAS
// 0.3.21, BLIS 0.9 and libxsmm 1.17 by measurement on the learner's shapes (docs/ppo.md, "The
// kernels"). Private to src/nn.
#pragma once

namespace sinav::nn {

// C (m, n) = alpha op(A) op(B) + beta C, row-major, on the calling thread only.
void gemm(bool trans_a, bool trans_b, int m, int n, int k, float alpha, const float* a, int lda,
          const float* b, int ldb, float beta, float* c, int ldc);

// Caps oneDNN at active_isa() before its first kernel is made (gemm calls it; idempotent).
void configure_gemm();

}  // namespace sinav::nn
