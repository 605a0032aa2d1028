// The bodies of the element-wise kernels (nn/kernels.h), included once by each of
// kernels_{avx512,avx2,baseline}.cc, which are compiled with that path's instruction set; the
// compiler vectorises the loops for it. Everything here is in a namespace of the including file's
// own (SINAV_NN_KERNELS), so no path's code is ever linked into another's (and no std:: template
// is instantiated here, whose one shared copy the linker could take from a wider path).
#ifndef SINAV_NN_KERNELS
#error "define SINAV_NN_KERNELS (the path's namespace) before including nn/kernels_impl.h"
#endif

#include <cmath>
#include <cstdint>

#include "nn/kernels.h"

namespace sinav::nn::SINAV_NN_KERNELS {
namespace {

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
  const float e = exp_approx(-2.0f * __builtin_fabsf(x));
  return __builtin_copysignf((1.0f - e) / (1.0f + e), x);
}

void add_rows(float* x, const float* bias, int rows, int n, int ld) {
  for (int r = 0; r < rows; ++r) {
    float* __restrict row = x + static_cast<size_t>(r) * ld;
    for (int j = 0; j < n; ++j) row[j] += bias[j];
  }
}

void add_column_sums(const float* x, int rows, int n, int ld, float* out) {
  for (int r = 0; r < rows; ++r) {
    const float* __restrict row = x + static_cast<size_t>(r) * ld;
    for (int j = 0; j < n; ++j) out[j] += row[j];
  }
}

void activate(float* x, size_t n, bool use_tanh) {
  if (use_tanh) {
    for (size_t i = 0; i < n; ++i) x[i] = tanh_approx(x[i]);
  } else {
    for (size_t i = 0; i < n; ++i) x[i] = x[i] > 0.0f ? x[i] : 0.0f;
  }
}

void activation_grad(float* __restrict d, const float* __restrict a, size_t n, bool use_tanh) {
  if (use_tanh) {
    for (size_t i = 0; i < n; ++i) d[i] = d[i] * (1.0f - a[i] * a[i]);
  } else {
    for (size_t i = 0; i < n; ++i) d[i] = a[i] > 0.0f ? d[i] : 0.0f;
  }
}

void cell_forward(float* __restrict g, const float* __restrict c, const float* __restrict h,
                  const float* keep, int batch, int hidden, float* __restrict c_out,
                  float* __restrict h_out, float* __restrict tanh_c) {
  const int H = hidden;
  for (int b = 0; b < batch; ++b) {
    float* __restrict gi = g + static_cast<size_t>(b) * 4 * H;
    float* __restrict gf = gi + H;
    float* __restrict gg = gi + 2 * H;
    float* __restrict go = gi + 3 * H;
    const size_t row = static_cast<size_t>(b) * H;
    const float* __restrict cb = c + row;
    const float* __restrict hb = h + row;
    float* __restrict co = c_out + row;
    float* __restrict ho = h_out + row;
    float* __restrict tc = tanh_c + row;
    for (int j = 0; j < H; ++j) {
      gi[j] = sigmoid(gi[j]);
      gf[j] = sigmoid(gf[j]);
      gg[j] = tanh_approx(gg[j]);
      go[j] = sigmoid(go[j]);
      const float c_new = gf[j] * cb[j] + gi[j] * gg[j];
      tc[j] = tanh_approx(c_new);
      co[j] = c_new;
      ho[j] = go[j] * tc[j];
    }
    if (keep[b] < 0.5f) {  // a padding row: the state passes through
      for (int j = 0; j < H; ++j) co[j] = cb[j];
      for (int j = 0; j < H; ++j) ho[j] = hb[j];
    }
  }
}

void cell_backward(const float* __restrict g, const float* __restrict c,
                   const float* __restrict tanh_c, const float* keep, int batch, int hidden,
                   const float* __restrict dh, float* __restrict dc, float* __restrict dg) {
  const int H = hidden;
  for (int b = 0; b < batch; ++b) {
    const size_t row = static_cast<size_t>(b) * H;
    float* __restrict dgi = dg + 4 * row;
    float* __restrict dgf = dgi + H;
    float* __restrict dgg = dgi + 2 * H;
    float* __restrict dgo = dgi + 3 * H;
    if (keep[b] < 0.5f) {  // a padding row: no gradient into its gates, dc passes through
      for (int j = 0; j < 4 * H; ++j) dgi[j] = 0.0f;
      continue;
    }
    const float* __restrict gi = g + 4 * row;
    const float* __restrict gf = gi + H;
    const float* __restrict gg = gi + 2 * H;
    const float* __restrict go = gi + 3 * H;
    const float* __restrict cb = c + row;
    const float* __restrict tc = tanh_c + row;
    const float* __restrict dhb = dh + row;
    float* __restrict dcb = dc + row;
    for (int j = 0; j < H; ++j) {
      const float t = tc[j];
      const float d_c = dcb[j] + dhb[j] * go[j] * (1.0f - t * t);
      const float d_o = dhb[j] * t;
      dgi[j] = d_c * gg[j] * gi[j] * (1.0f - gi[j]);
      dgf[j] = d_c * cb[j] * gf[j] * (1.0f - gf[j]);
      dgg[j] = d_c * gi[j] * (1.0f - gg[j] * gg[j]);
      dgo[j] = d_o * go[j] * (1.0f - go[j]);
      dcb[j] = d_c * gf[j];
    }
  }
}

void add(float* __restrict out, const float* __restrict x, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] += x[i];
}

double sum_of_squares(const float* x, size_t n) {
  constexpr size_t kLanes = 8;
  double lanes[kLanes] = {};
  size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (size_t k = 0; k < kLanes; ++k) lanes[k] += static_cast<double>(x[i + k]) * x[i + k];
  }
  double sq = 0.0;
  for (; i < n; ++i) sq += static_cast<double>(x[i]) * x[i];
  for (size_t k = 0; k < kLanes; ++k) sq += lanes[k];
  return sq;
}

void adam(const float* __restrict grad, float* __restrict params, float* __restrict m,
          float* __restrict v, size_t n, float clip, float step_size, float bias2_sqrt, float eps) {
  constexpr float b1 = 0.9f, b2 = 0.999f;
  const float one_b1 = static_cast<float>(1.0 - 0.9), one_b2 = static_cast<float>(1.0 - 0.999);
  for (size_t i = 0; i < n; ++i) {
    const float g = grad[i] * clip;
    m[i] = m[i] * b1 + g * one_b1;
    v[i] = v[i] * b2 + one_b2 * g * g;
    const float denom = __builtin_sqrtf(v[i]) / bias2_sqrt + eps;
    params[i] = params[i] - step_size * (m[i] / denom);
  }
}

}  // namespace

const Kernels& table() {
  static const Kernels k{add_rows,     add_column_sums, activate, activation_grad,
                         cell_forward, cell_backward,   add,      sum_of_squares,
                         adam};
  return k;
}

}  // namespace sinav::nn::SINAV_NN_KERNELS
