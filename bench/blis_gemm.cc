// BLIS's sgemm for bench/gemm_candidates_bench.cc, in a file of its own: blis.h brings a cblas.h
// of its own that clashes with OpenBLAS's.
#include <blis.h>

void blis_gemm(bool ta, bool tb, int m, int n, int k, const float* a, int lda, const float* b,
               int ldb, float beta, float* c, int ldc) {
  float alpha = 1.0f;
  bli_sgemm(ta ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE, tb ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE, m, n,
            k, &alpha, const_cast<float*>(a), lda, 1, const_cast<float*>(b), ldb, 1, &beta, c, ldc,
            1);
}

const char* blis_arch() { return bli_arch_string(bli_arch_query_id()); }
