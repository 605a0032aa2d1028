#include "nn/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/kernels.h"
#include "sinav/base/rng.h"

// The element-wise loops are compiled three times and chosen when the program starts.
#define SINAV_NN_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))

namespace sinav::nn {
namespace {

void add_tensor(ParamLayout* l, const std::string& name, std::vector<long> shape) {
  ParamTensor t;
  t.name = name;
  t.offset = l->total;
  t.size = 1;
  for (long d : shape) t.size *= static_cast<size_t>(d);
  t.shape = std::move(shape);
  l->total += t.size;
  l->tensors.push_back(std::move(t));
}

int last(const ParamLayout& l) { return static_cast<int>(l.tensors.size()) - 1; }

// Adds the layers of one MLP head; returns nothing, fills w/b indices (output layer last).
void add_mlp(ParamLayout* l, const std::string& prefix, const std::string& out_name, int in,
             const std::vector<int>& widths, int out, std::vector<int>* w, std::vector<int>* b) {
  for (size_t i = 0; i < widths.size(); ++i) {
    add_tensor(l, prefix + std::to_string(i) + ".weight", {widths[i], in});
    w->push_back(last(*l));
    add_tensor(l, prefix + std::to_string(i) + ".bias", {widths[i]});
    b->push_back(last(*l));
    in = widths[i];
  }
  add_tensor(l, out_name + ".weight", {out, in});
  w->push_back(last(*l));
  add_tensor(l, out_name + ".bias", {out});
  b->push_back(last(*l));
}

// ---------------------------------------------------------------------------------------------
// Element-wise kernels.

// Bias added to every row of x (rows, n).
SINAV_NN_CLONES void add_rows(float* x, const float* bias, int rows, int n) {
  for (int r = 0; r < rows; ++r) {
    float* row = x + static_cast<size_t>(r) * n;
    for (int j = 0; j < n; ++j) row[j] += bias[j];
  }
}

// out[j] += sum over rows of x[r, j].
SINAV_NN_CLONES void add_column_sums(const float* x, int rows, int n, float* out) {
  for (int r = 0; r < rows; ++r) {
    const float* row = x + static_cast<size_t>(r) * n;
    for (int j = 0; j < n; ++j) out[j] += row[j];
  }
}

SINAV_NN_CLONES void activate(float* x, size_t n, bool use_tanh) {
  if (use_tanh) {
    for (size_t i = 0; i < n; ++i) x[i] = tanh_approx(x[i]);
  } else {
    for (size_t i = 0; i < n; ++i) x[i] = x[i] > 0.0f ? x[i] : 0.0f;
  }
}

// d (n) *= f'(z) given the activation's output a.
SINAV_NN_CLONES void activation_grad(float* d, const float* a, size_t n, bool use_tanh) {
  if (use_tanh) {
    for (size_t i = 0; i < n; ++i) d[i] = d[i] * (1.0f - a[i] * a[i]);
  } else {
    for (size_t i = 0; i < n; ++i) d[i] = a[i] > 0.0f ? d[i] : 0.0f;
  }
}

// One LSTM step for a batch: g (B, 4H) holds the pre-activations and gets the activated gates.
// A row with keep 0 carries (h, c) over unchanged.
SINAV_NN_CLONES void cell_forward(float* __restrict g, const float* __restrict c,
                                  const float* __restrict h, const float* keep, int batch,
                                  int hidden, float* __restrict c_out, float* __restrict h_out,
                                  float* __restrict tanh_c) {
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
      std::copy_n(cb, H, co);
      std::copy_n(hb, H, ho);
    }
  }
}

// The step's backward: dh, dc (B, H) are the gradients of h_out, c_out; writes the gradients of
// the gate pre-activations to dg (B, 4H) (0 for padding rows) and replaces dc by the gradient of
// the incoming c. The gradient of the incoming h is dg W_hh (real rows) or dh (padding rows).
SINAV_NN_CLONES void cell_backward(const float* __restrict g, const float* __restrict c,
                                   const float* __restrict tanh_c, const float* keep, int batch,
                                   int hidden, const float* __restrict dh, float* __restrict dc,
                                   float* __restrict dg) {
  const int H = hidden;
  for (int b = 0; b < batch; ++b) {
    const size_t row = static_cast<size_t>(b) * H;
    float* __restrict dgi = dg + 4 * row;
    float* __restrict dgf = dgi + H;
    float* __restrict dgg = dgi + 2 * H;
    float* __restrict dgo = dgi + 3 * H;
    if (keep[b] < 0.5f) {  // a padding row: no gradient into its gates, dc passes through
      std::fill_n(dgi, 4 * H, 0.0f);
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

// ---------------------------------------------------------------------------------------------
// Initialisation.

// Rows x cols with orthonormal rows or columns (whichever are fewer), times gain: Gram-Schmidt
// on a Gaussian matrix, as torch.nn.init.orthogonal_ (QR with the signs of R's diagonal).
void orthogonal(float* w, int rows, int cols, double gain, Rng& rng) {
  const int n = std::max(rows, cols), k = std::min(rows, cols);
  std::vector<double> q(static_cast<size_t>(n) * k);  // k orthonormal vectors of length n
  for (double& v : q) v = rng.normal();
  for (int a = 0; a < k; ++a) {
    double* qa = &q[static_cast<size_t>(a) * n];
    for (int pass = 0; pass < 2; ++pass) {  // twice for numerical orthogonality
      for (int b = 0; b < a; ++b) {
        const double* qb = &q[static_cast<size_t>(b) * n];
        double d = 0.0;
        for (int i = 0; i < n; ++i) d += qa[i] * qb[i];
        for (int i = 0; i < n; ++i) qa[i] -= d * qb[i];
      }
    }
    double norm = 0.0;
    for (int i = 0; i < n; ++i) norm += qa[i] * qa[i];
    norm = std::sqrt(norm);
    for (int i = 0; i < n; ++i) qa[i] /= norm;
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      // rows >= cols: column c is vector c; otherwise row r is vector r.
      const double v = rows >= cols ? q[static_cast<size_t>(c) * n + r] : q[static_cast<size_t>(r) * n + c];
      w[static_cast<size_t>(r) * cols + c] = static_cast<float>(gain * v);
    }
  }
}

}  // namespace

ParamLayout param_layout(const NetShape& s) {
  if (s.rows < 1 || s.robot_part < 0 || s.row_size < s.robot_part || s.hidden < 1) {
    throw std::invalid_argument("nn::param_layout: rows >= 1, row_size >= robot_part >= 0 and "
                                "hidden >= 1");
  }
  ParamLayout l;
  const int G = 4 * s.hidden;
  add_tensor(&l, "lstm.weight_ih_l0", {G, s.row_size});
  l.w_ih = last(l);
  add_tensor(&l, "lstm.weight_hh_l0", {G, s.hidden});
  l.w_hh = last(l);
  add_tensor(&l, "lstm.bias_ih_l0", {G});
  l.b_ih = last(l);
  add_tensor(&l, "lstm.bias_hh_l0", {G});
  l.b_hh = last(l);
  add_mlp(&l, "pi", "pi_out", s.features(), s.policy_layers, kActionSize, &l.pi_w, &l.pi_b);
  add_mlp(&l, "v", "v_out", s.features(), s.value_layers, 1, &l.v_w, &l.v_b);
  add_tensor(&l, "log_std", {kActionSize});
  l.log_std = last(l);
  l.policy_total = l.total;
  if (s.aux_head) {
    add_tensor(&l, "aux.weight", {1, s.hidden});
    l.aux_w = last(l);
    add_tensor(&l, "aux.bias", {1});
    l.aux_b = last(l);
  }
  return l;
}

void Workspace::resize(const NetShape& s, int b) {
  if (b == batch && !x.empty()) return;
  batch = b;
  const size_t T = s.rows, B = b, F = s.row_size, H = s.hidden, G = 4 * H;
  x.assign(T * B * F, 0.0f);
  gates.assign(T * B * G, 0.0f);
  h.assign((T + 1) * B * H, 0.0f);
  c.assign((T + 1) * B * H, 0.0f);
  tanh_c.assign(T * B * H, 0.0f);
  keep.assign(T * B, 1.0f);
  features.assign(B * s.features(), 0.0f);
  pi_act.resize(s.policy_layers.size());
  for (size_t i = 0; i < pi_act.size(); ++i) pi_act[i].assign(B * s.policy_layers[i], 0.0f);
  v_act.resize(s.value_layers.size());
  for (size_t i = 0; i < v_act.size(); ++i) v_act[i].assign(B * s.value_layers[i], 0.0f);
  mean.assign(B * kActionSize, 0.0f);
  value.assign(B, 0.0f);
  aux.assign(s.aux_head ? T * B : 0, 0.0f);
  d_gates.assign(T * B * G, 0.0f);
  dh.assign(B * H, 0.0f);
  dc.assign(B * H, 0.0f);
  dh_next.assign(B * H, 0.0f);
  size_t width = s.features();
  for (int w : s.policy_layers) width = std::max<size_t>(width, w);
  for (int w : s.value_layers) width = std::max<size_t>(width, w);
  d_features.assign(B * s.features(), 0.0f);
  d_a.assign(B * width, 0.0f);
  d_b.assign(B * width, 0.0f);
}

ActorCritic::ActorCritic(NetShape shape) : shape_(std::move(shape)), layout_(param_layout(shape_)) {}

std::vector<float> ActorCritic::initial_params(unsigned long long seed, double log_std_init) const {
  std::vector<float> p(layout_.total, 0.0f);
  Rng rng(seed);
  const double bound = 1.0 / std::sqrt(static_cast<double>(shape_.hidden));
  for (int index : {layout_.w_ih, layout_.w_hh, layout_.b_ih, layout_.b_hh}) {
    const ParamTensor& t = layout_.tensors[index];
    for (size_t i = 0; i < t.size; ++i) p[t.offset + i] = static_cast<float>(rng.uniform(-bound, bound));
  }
  auto init_head = [&](const std::vector<int>& w, double out_gain) {
    for (size_t l = 0; l < w.size(); ++l) {
      const ParamTensor& t = layout_.tensors[w[l]];
      const double gain = l + 1 == w.size() ? out_gain : std::sqrt(2.0);
      orthogonal(&p[t.offset], static_cast<int>(t.shape[0]), static_cast<int>(t.shape[1]), gain,
                 rng);
    }
  };  // biases stay 0
  init_head(layout_.pi_w, 0.01);
  init_head(layout_.v_w, 1.0);
  const ParamTensor& ls = layout_.tensors[layout_.log_std];
  for (size_t i = 0; i < ls.size; ++i) p[ls.offset + i] = static_cast<float>(log_std_init);
  return p;
}

void ActorCritic::mlp_forward(const float* params, const std::vector<int>& w,
                              const std::vector<int>& b, const std::vector<int>& widths, int out,
                              int batch, const float* features,
                              std::vector<std::vector<float>>* act, float* result) const {
  const float* in = features;
  int in_width = shape_.features();
  for (size_t l = 0; l <= widths.size(); ++l) {
    const bool output = l == widths.size();
    const int width = output ? out : widths[l];
    float* z = output ? result : (*act)[l].data();
    gemm(false, true, batch, width, in_width, 1.0f, in, in_width, tensor(params, w[l]), in_width,
         0.0f, z, width);
    add_rows(z, tensor(params, b[l]), batch, width);
    if (!output) activate(z, static_cast<size_t>(batch) * width, shape_.tanh);
    in = z;
    in_width = width;
  }
}

void ActorCritic::forward(const float* params, const float* obs, const float* mask, int batch,
                          Workspace* ws, bool with_value) const {
  ws->resize(shape_, batch);
  const int T = shape_.rows, F = shape_.row_size, H = shape_.hidden, G = 4 * H, B = batch;
  // The rows time-major, so that each step's inputs and states are contiguous.
  for (int b = 0; b < B; ++b) {
    for (int t = 0; t < T; ++t) {
      std::copy_n(obs + (static_cast<size_t>(b) * T + t) * F, F,
                  ws->x.data() + (static_cast<size_t>(t) * B + b) * F);
      ws->keep[static_cast<size_t>(t) * B + b] =
          mask == nullptr || mask[static_cast<size_t>(b) * T + t] > 0.5f ? 1.0f : 0.0f;
    }
  }
  // Input projections of every row in one product, plus both biases.
  float* gates = ws->gates.data();
  gemm(false, true, T * B, G, F, 1.0f, ws->x.data(), F, tensor(params, layout_.w_ih), F, 0.0f,
       gates, G);
  add_rows(gates, tensor(params, layout_.b_ih), T * B, G);
  add_rows(gates, tensor(params, layout_.b_hh), T * B, G);
  const size_t state = static_cast<size_t>(B) * H;
  std::fill_n(ws->h.data(), state, 0.0f);
  std::fill_n(ws->c.data(), state, 0.0f);
  for (int t = 0; t < T; ++t) {
    float* g = gates + t * B * static_cast<size_t>(G);
    const float* h = ws->h.data() + t * state;
    gemm(false, true, B, G, H, 1.0f, h, H, tensor(params, layout_.w_hh), H, 1.0f, g, G);
    cell_forward(g, ws->c.data() + t * state, h, ws->keep.data() + static_cast<size_t>(t) * B, B,
                 H, ws->c.data() + (t + 1) * state, ws->h.data() + (t + 1) * state,
                 ws->tanh_c.data() + t * state);
  }
  if (shape_.aux_head) {  // r_prox of each row from the state after it: h[1..T] in one product
    gemm(false, true, T * B, 1, H, 1.0f, ws->h.data() + state, H, tensor(params, layout_.aux_w),
         H, 0.0f, ws->aux.data(), 1);
    const float bias = *tensor(params, layout_.aux_b);
    for (float& a : ws->aux) a += bias;
  }
  // Features: the last hidden state and o_0 of the last (closest) row.
  const int nf = shape_.features();
  for (int b = 0; b < B; ++b) {
    float* f = ws->features.data() + static_cast<size_t>(b) * nf;
    std::copy_n(ws->h.data() + T * state + static_cast<size_t>(b) * H, H, f);
    std::copy_n(obs + (static_cast<size_t>(b) * T + (T - 1)) * F, shape_.robot_part, f + H);
  }
  mlp_forward(params, layout_.pi_w, layout_.pi_b, shape_.policy_layers, kActionSize, B,
              ws->features.data(), &ws->pi_act, ws->mean.data());
  if (!with_value) return;
  mlp_forward(params, layout_.v_w, layout_.v_b, shape_.value_layers, 1, B, ws->features.data(),
              &ws->v_act, ws->value.data());
}

void ActorCritic::mlp_backward(const float* params, const std::vector<int>& w,
                               const std::vector<int>& b, const std::vector<int>& widths, int out,
                               int batch, const std::vector<std::vector<float>>& act,
                               const float* d_out, Workspace* ws, float* grad,
                               float beta_features) const {
  const int nf = shape_.features();
  // d: the gradient of the current layer's output (after the activation for hidden layers).
  const float* d = d_out;
  int width = out;
  float* next = ws->d_a.data();
  float* spare = ws->d_b.data();
  for (int l = static_cast<int>(widths.size()); l >= 0; --l) {
    const bool first = l == 0;
    const float* in = first ? ws->features.data() : act[l - 1].data();
    const int in_width = first ? nf : widths[l - 1];
    gemm(true, false, width, in_width, batch, 1.0f, d, width, in, in_width, 1.0f,
         tensor(grad, w[l]), in_width);
    add_column_sums(d, batch, width, tensor(grad, b[l]));
    if (first) {
      gemm(false, false, batch, nf, width, 1.0f, d, width, tensor(params, w[l]), nf,
           beta_features, ws->d_features.data(), nf);
      break;
    }
    gemm(false, false, batch, in_width, width, 1.0f, d, width, tensor(params, w[l]), in_width,
         0.0f, next, in_width);
    activation_grad(next, act[l - 1].data(), static_cast<size_t>(batch) * in_width, shape_.tanh);
    d = next;
    std::swap(next, spare);
    width = in_width;
  }
}

void ActorCritic::backward(const float* params, const float* d_mean, const float* d_value,
                           Workspace* ws, float* grad, const float* d_aux) const {
  const int T = shape_.rows, F = shape_.row_size, H = shape_.hidden, G = 4 * H, B = ws->batch;
  mlp_backward(params, layout_.pi_w, layout_.pi_b, shape_.policy_layers, kActionSize, B,
               ws->pi_act, d_mean, ws, grad, 0.0f);
  mlp_backward(params, layout_.v_w, layout_.v_b, shape_.value_layers, 1, B, ws->v_act, d_value,
               ws, grad, 1.0f);
  // Back through the LSTM, last row first.
  const int nf = shape_.features();
  const size_t state = static_cast<size_t>(B) * H;
  for (int b = 0; b < B; ++b) {
    std::copy_n(ws->d_features.data() + static_cast<size_t>(b) * nf, H,
                ws->dh.data() + static_cast<size_t>(b) * H);
  }
  std::fill(ws->dc.begin(), ws->dc.end(), 0.0f);
  const float* w_hh = tensor(params, layout_.w_hh);
  const bool aux = shape_.aux_head && d_aux != nullptr;
  const float* w_aux = aux ? tensor(params, layout_.aux_w) : nullptr;
  for (int t = T - 1; t >= 0; --t) {
    const float* keep = ws->keep.data() + static_cast<size_t>(t) * B;
    if (aux) {  // the aux head read h[t + 1]
      for (int b = 0; b < B; ++b) {
        const float d = d_aux[static_cast<size_t>(t) * B + b];
        float* dh = ws->dh.data() + static_cast<size_t>(b) * H;
        for (int j = 0; j < H; ++j) dh[j] += d * w_aux[j];
      }
    }
    float* dg = ws->d_gates.data() + t * B * static_cast<size_t>(G);
    cell_backward(ws->gates.data() + t * B * static_cast<size_t>(G), ws->c.data() + t * state,
                  ws->tanh_c.data() + t * state, keep, B, H, ws->dh.data(), ws->dc.data(), dg);
    if (t == 0) break;  // h[0] is the constant 0
    gemm(false, false, B, H, G, 1.0f, dg, G, w_hh, H, 0.0f, ws->dh_next.data(), H);
    for (int b = 0; b < B; ++b) {  // a padding row passed h through unchanged
      if (keep[b] > 0.5f) continue;
      std::copy_n(ws->dh.data() + static_cast<size_t>(b) * H, H,
                  ws->dh_next.data() + static_cast<size_t>(b) * H);
    }
    std::swap(ws->dh, ws->dh_next);
  }
  // The weight gradients of every step in one product each.
  gemm(true, false, G, F, T * B, 1.0f, ws->d_gates.data(), G, ws->x.data(), F, 1.0f,
       tensor(grad, layout_.w_ih), F);
  gemm(true, false, G, H, T * B, 1.0f, ws->d_gates.data(), G, ws->h.data(), H, 1.0f,
       tensor(grad, layout_.w_hh), H);
  add_column_sums(ws->d_gates.data(), T * B, G, tensor(grad, layout_.b_ih));
  add_column_sums(ws->d_gates.data(), T * B, G, tensor(grad, layout_.b_hh));
  if (aux) {
    gemm(true, false, 1, H, T * B, 1.0f, d_aux, 1, ws->h.data() + state, H, 1.0f,
         tensor(grad, layout_.aux_w), H);
    add_column_sums(d_aux, T * B, 1, tensor(grad, layout_.aux_b));
  }
}

}  // namespace sinav::nn
