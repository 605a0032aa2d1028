// The paper's actor-critic (SPEC §7, docs/ppo.md) with hand-written forward and backward passes
// over contiguous float buffers: an LSTM over the human rows (masked: a padding row leaves the
// state unchanged), its last hidden state joined with the robot part o_0 of the last row, two
// MLPs (policy mean, value). Matrix products go to oneDNN's sgemm (nn/gemm.h), the element-wise
// loops to the kernels of the CPU's widest vector unit (nn/kernels.h); no allocation once a
// Workspace has seen its batch size. Torch-free.
//
// The passes can be split over threads: forward_rows and backward_rows work on a range of the
// batch's samples (any ranges, in any order, on any thread), weight_gradient on one piece of the
// parameters once every sample's backward_rows is done. The pieces' results do not depend on how
// the samples were split.
//
// Parameters are one flat float array in libtorch's registration order (src/rl/policy.cc), so
// the two back ends exchange them as they are: lstm weight_ih (4H, F), weight_hh (4H, H), bias_ih
// (4H), bias_hh (4H); for each policy layer weight (out, in), bias (out); pi_out (2, in), (2);
// the value layers; v_out (1, in), (1); log_std (2). Gate order i, f, g, o, as torch's.
//
// Beyond the paper (NetShape::aux_head, ppo.aux_r_prox, docs/adaptation.md): an auxiliary head
// reads the LSTM's state after each row and predicts that row's human's hidden r_prox, a
// supervised loss beside PPO's that shapes the shared features. Its tensors come last (aux
// (1, H), (1)), after everything the policy acts with, and are not exported.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sinav::nn {

constexpr int kActionSize = 2;

// The network's input and layers. The input is what the env's observation is (env/observation.h;
// rl fills this from the config): `rows` rows of `row_size` values, each row starting with the
// robot part o_0 of `robot_part` values.
struct NetShape {
  int rows = 7;        // human rows per observation (T)
  int row_size = 88;   // values per row (F)
  int robot_part = 6;  // o_0's values at the start of every row
  int hidden = 64;     // LSTM hidden size (H)
  std::vector<int> policy_layers{256, 256};
  std::vector<int> value_layers{256, 256};
  bool tanh = false;   // MLP activation: ReLU (false) or tanh
  bool aux_head = false;  // the per-row r_prox head (above)

  int features() const { return hidden + robot_part; }
};

// One tensor of the flat parameter array.
struct ParamTensor {
  std::string name;            // libtorch's name ("lstm.weight_ih_l0", "pi0.weight", ...)
  size_t offset = 0, size = 0;
  std::vector<long> shape;
};

// Where every tensor lives; `total` floats in all.
struct ParamLayout {
  std::vector<ParamTensor> tensors;
  size_t total = 0;
  // Indices into `tensors`.
  int w_ih = 0, w_hh = 0, b_ih = 0, b_hh = 0, log_std = 0;
  std::vector<int> pi_w, pi_b, v_w, v_b;  // hidden layers, then the output layer last
  int aux_w = -1, aux_b = -1;             // the aux head's, when NetShape::aux_head
  size_t policy_total = 0;                // floats of the network without the aux head
};
ParamLayout param_layout(const NetShape& shape);

// Every intermediate of one forward pass that the backward pass reads, sized for `batch`.
struct Workspace {
  int batch = 0;
  std::vector<float> x;        // (T, B, F): the rows, time-major
  std::vector<float> gates;    // (T, B, 4H): activated gates i, f, g, o
  std::vector<float> h, c;     // (T + 1, B, H): state before step t (h[0] = c[0] = 0)
  std::vector<float> tanh_c;   // (T, B, H): tanh of the new cell state of step t
  std::vector<float> keep;     // (T, B): 1 for a real row, 0 for padding
  std::vector<float> features; // (B, H + 6)
  std::vector<std::vector<float>> pi_act, v_act;  // per layer (B, width), after the activation
  std::vector<float> mean, value;                 // (B, 2), (B)
  std::vector<float> aux;                         // (T, B): the aux head's r_prox per row
  // What backward_rows leaves for weight_gradient.
  std::vector<std::vector<float>> pi_delta, v_delta;  // per layer and the output (B, width): dL/dz
  std::vector<float> d_gates;                         // (T, B, 4H): dL/d(gate pre-activations)
  std::vector<float> d_aux;                           // (T, B): dL/daux (0 without one)
  // Backward scratch.
  std::vector<float> dh, dc, dh_next;  // (B, H)
  std::vector<float> d_features;       // (B, H + 6)
  void resize(const NetShape& shape, int batch);
};

class ActorCritic {
 public:
  explicit ActorCritic(NetShape shape);

  const NetShape& shape() const { return shape_; }
  const ParamLayout& layout() const { return layout_; }
  size_t num_params() const { return layout_.total; }

  // SB3's initialisation as the torch back end: orthogonal weights (gain sqrt 2 for hidden
  // layers, 0.01 for the mean, 1 for the value), zero biases, torch's LSTM default U(-1/sqrt H,
  // 1/sqrt H), log_std = log_std_init. Uses `seed` (not bit-equal to torch's generator).
  std::vector<float> initial_params(unsigned long long seed, double log_std_init) const;

  // obs (B, T, F), mask (B, T) (nullptr: every row real). Fills ws->mean (B, 2), ws->value (B)
  // (unless with_value is false: inference needs the mean only) and everything backward needs.
  // transposed: as forward_rows's.
  void forward(const float* params, const float* obs, const float* mask, int batch, Workspace* ws,
               bool with_value = true, const float* transposed = nullptr) const;

  // Adds the gradient of L to `grad` (num_params floats) given dL/dmean (B, 2) and dL/dvalue (B)
  // of the last forward on `ws`, and dL/daux (T, B) when the aux head is there (nullptr: 0).
  // log_std's gradient is the caller's (it does not depend on the observations).
  void backward(const float* params, const float* d_mean, const float* d_value, Workspace* ws,
                float* grad, const float* d_aux = nullptr) const;

  // forward for samples [begin, end) of a batch of ws->batch (ws->resize first); obs and mask
  // are the whole batch's. `transposed` (may be null): transpose_weights(params), which the
  // products then read instead of params' own weights.
  void forward_rows(const float* params, const float* obs, const float* mask, int begin, int end,
                    Workspace* ws, bool with_value = true, const float* transposed = nullptr) const;

  // `out` (num_params floats): params with every weight matrix transposed from (out, in) to
  // (in, out) in place of its tensor, the other tensors as they are: forward_rows's `transposed`.
  // oneDNN's AVX2 and AVX-512 sgemm run a product of few rows with weights so laid out faster
  // (16 x 256 x 256: 12.6 against 17.9 µs on AVX-512), to the same bits at some row counts only
  // (nn::InferenceWeights checks). transposing_pays() is false on the SSE4.1 path, where such
  // products run 7 % slower.
  bool transposing_pays() const;
  void transpose_weights(const float* params, float* out) const;

  // backward's first half for samples [begin, end): the gradients of every layer's output
  // (Workspace::pi_delta, v_delta, d_gates, d_aux). d_mean, d_value, d_aux: the whole batch's.
  void backward_rows(const float* params, const float* d_mean, const float* d_value,
                     const float* d_aux, int begin, int end, Workspace* ws) const;

  // backward's second half: the gradient of the parameters of piece `piece` (< weight_pieces(),
  // disjoint parts of every tensor but log_std) over all samples, added to `grad` (accumulate)
  // or written over it. Reads ws only, so the pieces may run at once on several threads.
  int weight_pieces() const { return static_cast<int>(pieces_.size()); }
  void weight_gradient(int piece, const Workspace& ws, float* grad, bool accumulate) const;

 private:
  // A block of rows [row_begin, row_end) of one weight tensor and its bias: the LSTM's input or
  // recurrent weights (with both biases for the input piece), the aux head, or layer `layer` of
  // the policy or value MLP. Made largest first, so that threads taking them in turn finish
  // together.
  struct Piece {
    enum class Kind { kLstmInput, kLstmRecurrent, kAux, kPolicy, kValue } kind;
    int layer = 0, row_begin = 0, row_end = 0;
    double flops = 0.0;  // per sample
  };
  std::vector<Piece> make_pieces() const;

  const float* tensor(const float* params, int index) const {
    return params + layout_.tensors[index].offset;
  }
  float* tensor(float* params, int index) const { return params + layout_.tensors[index].offset; }
  // out (m, rows of weight tensor `w`) = in (m, its columns) times the tensor transposed, plus
  // beta out: from `transposed` (transpose_weights) when it is not null.
  void times_weights(int m, int w, const float* params, const float* transposed, const float* in,
                     int ld_in, float beta, float* out, int ld_out) const;
  // One MLP head on samples [begin, end).
  void mlp_forward(const float* params, const float* transposed, const std::vector<int>& w,
                   const std::vector<int>& b, const std::vector<int>& widths, int out, int begin,
                   int end, const Workspace& ws_in, std::vector<std::vector<float>>* act,
                   float* result) const;
  // Its deltas from d_out (B, out), and dL/dfeatures added (beta_features 1) or written (0).
  void mlp_backward(const float* params, const std::vector<int>& w, const std::vector<int>& widths,
                    int out, int begin, int end, const std::vector<std::vector<float>>& act,
                    const float* d_out, std::vector<std::vector<float>>* delta, Workspace* ws,
                    float beta_features) const;

  NetShape shape_;
  ParamLayout layout_;
  std::vector<Piece> pieces_;
};

}  // namespace sinav::nn
