// Element-wise kernels of the fused actor-critic: a polynomial exp that vectorises (the loops are
// compiled for AVX-512, AVX2 and baseline x86-64 and picked at run time), sigmoid and tanh on top
// of it, and the BLAS product. Private to src/nn.
#pragma once

#include <cmath>
#include <cstdint>

namespace sinav::nn {

// C (m, n) = alpha op(A) op(B) + beta C, row-major, OpenBLAS sgemm.
void gemm(bool trans_a, bool trans_b, int m, int n, int k, float alpha, const float* a, int lda,
          const float* b, int ldb, float beta, float* c, int ldc);

// exp(x) for float x to ~1 ulp on [-87, 88] (inputs are clamped there): 2^n p(r) with n the
// nearest integer to x / ln 2 (rounded by adding 1.5 * 2^23), r = x - n ln 2 in two parts, and a
// degree-7 Taylor polynomial for exp(r) on |r| <= ln 2 / 2.
inline float exp_approx(float x) {
  x = x < -87.0f ? -87.0f : x;  // (ternaries, not fmin/fmax, so that the loops vectorise)
  x = x > 88.0f ? 88.0f : x;
  const float shifted = x * 1.44269504088896341f + 12582912.0f;
  const float n = shifted - 12582912.0f;
  const float r = (x - n * 0.693359375f) - n * -2.12194440e-4f;
  const float p =
      1.0f + r * (1.0f + r * (0.5f + r * (0.166666672f +
                                          r * (0.0416666679f +
                                               r * (0.00833333377f +
                                                    r * (0.00138888892f + r * 0.000198412701f))))));
  const int32_t bits = __builtin_bit_cast(int32_t, shifted);
  return p * __builtin_bit_cast(float, (bits - 0x4B400000 + 127) << 23);
}

inline float sigmoid(float x) { return 1.0f / (1.0f + exp_approx(-x)); }

// tanh(x) = sign(x) (1 - e) / (1 + e) with e = exp(-2 |x|).
inline float tanh_approx(float x) {
  const float e = exp_approx(-2.0f * std::fabs(x));
  return std::copysign((1.0f - e) / (1.0f + e), x);
}

}  // namespace sinav::nn
