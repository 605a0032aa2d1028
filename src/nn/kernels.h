// The fused network's element-wise kernels (bias rows, column sums, activations, the LSTM cell
// forward and backward, the gradient norm and Adam), compiled once per nn::Isa
// (kernels_{avx512,avx2,baseline}.cc from kernels_impl.h) and picked at run time by
// nn::active_isa(). Every path gives the same bits: the loops are element-wise IEEE operations
// in a fixed order without FMA contraction. Private to src/nn.
#pragma once

#include <cstddef>

#include "nn/isa.h"

namespace sinav::nn {

struct Kernels {
  // x (rows, n; row stride ld) += bias on every row.
  void (*add_rows)(float* x, const float* bias, int rows, int n, int ld);
  // out[j] += the sum over rows of x[r, j] (rows, n; row stride ld).
  void (*add_column_sums)(const float* x, int rows, int n, int ld, float* out);
  // x (n) = relu(x) or tanh(x).
  void (*activate)(float* x, size_t n, bool use_tanh);
  // d (n) *= f'(z) given the activation's output a.
  void (*activation_grad)(float* d, const float* a, size_t n, bool use_tanh);
  // One LSTM step for `batch` rows: g (batch, 4H) holds the gate pre-activations and gets the
  // activated gates i, f, g, o; a row with keep 0 carries (h, c) over unchanged.
  void (*cell_forward)(float* g, const float* c, const float* h, const float* keep, int batch,
                       int hidden, float* c_out, float* h_out, float* tanh_c);
  // The step's backward: dh, dc (batch, H) are the gradients of h_out, c_out; writes the gates'
  // pre-activation gradients to dg (batch, 4H) (0 for padding rows) and replaces dc by the
  // gradient of the incoming c.
  void (*cell_backward)(const float* g, const float* c, const float* tanh_c, const float* keep,
                        int batch, int hidden, const float* dh, float* dc, float* dg);
  // out (n) += x (n).
  void (*add)(float* out, const float* x, size_t n);
  // The sum of squares of x (n) in double: eight running sums in a fixed order.
  double (*sum_of_squares)(const float* x, size_t n);
  // Adam (torch's formulas, betas 0.9 and 0.999) on n elements, the gradient scaled by clip.
  void (*adam)(const float* grad, float* params, float* m, float* v, size_t n, float clip,
               float step_size, float bias2_sqrt, float eps);
};

// The table of active_isa().
const Kernels& kernels();

// Each path's table (on a CPU that has the path).
const Kernels& baseline_kernels();
const Kernels& avx2_kernels();
const Kernels& avx512_kernels();

}  // namespace sinav::nn
