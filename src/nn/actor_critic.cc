#include "nn/actor_critic.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/gemm.h"
#include "nn/isa.h"
#include "nn/kernels.h"
#include "sinav/base/rng.h"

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
    throw std::invalid_argument(
        "nn::param_layout: rows >= 1, row_size >= robot_part >= 0 and "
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
  auto deltas = [&](const std::vector<int>& widths, int out, std::vector<std::vector<float>>* d) {
    d->resize(widths.size() + 1);
    for (size_t i = 0; i < widths.size(); ++i) (*d)[i].assign(B * widths[i], 0.0f);
    d->back().assign(B * out, 0.0f);
  };
  deltas(s.policy_layers, kActionSize, &pi_delta);
  deltas(s.value_layers, 1, &v_delta);
  d_gates.assign(T * B * G, 0.0f);
  d_aux.assign(s.aux_head ? T * B : 0, 0.0f);
  dh.assign(B * H, 0.0f);
  dc.assign(B * H, 0.0f);
  dh_next.assign(B * H, 0.0f);
  d_features.assign(B * s.features(), 0.0f);
}

ActorCritic::ActorCritic(NetShape shape)
    : shape_(std::move(shape)), layout_(param_layout(shape_)), pieces_(make_pieces()) {}

std::vector<ActorCritic::Piece> ActorCritic::make_pieces() const {
  const int T = shape_.rows, F = shape_.row_size, H = shape_.hidden, G = 4 * H;
  std::vector<Piece> pieces;
  // Tensors of more rows than this are cut in two, so that two threads share out the largest.
  constexpr int kSplitRows = 128;
  auto add = [&](Piece::Kind kind, int layer, int rows, double flops_per_row) {
    const int parts = rows >= kSplitRows ? 2 : 1;
    for (int p = 0; p < parts; ++p) {
      Piece piece{kind, layer, rows * p / parts, rows * (p + 1) / parts, 0.0};
      piece.flops = (piece.row_end - piece.row_begin) * flops_per_row;
      pieces.push_back(piece);
    }
  };
  add(Piece::Kind::kLstmInput, 0, G, 2.0 * T * F);
  add(Piece::Kind::kLstmRecurrent, 0, G, 2.0 * T * H);
  if (shape_.aux_head) add(Piece::Kind::kAux, 0, 1, 2.0 * T * H);
  auto add_mlp = [&](Piece::Kind kind, const std::vector<int>& widths, int out) {
    int in = shape_.features();
    for (size_t l = 0; l <= widths.size(); ++l) {
      const int width = l == widths.size() ? out : widths[l];
      add(kind, static_cast<int>(l), width, 2.0 * in);
      in = width;
    }
  };
  add_mlp(Piece::Kind::kPolicy, shape_.policy_layers, kActionSize);
  add_mlp(Piece::Kind::kValue, shape_.value_layers, 1);
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const Piece& a, const Piece& b) { return a.flops > b.flops; });
  return pieces;
}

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

bool ActorCritic::transposing_pays() const { return active_isa() != Isa::kBaseline; }

void ActorCritic::transpose_weights(const float* params, float* out) const {
  std::copy_n(params, layout_.total, out);
  std::vector<int> weights{layout_.w_ih, layout_.w_hh};
  weights.insert(weights.end(), layout_.pi_w.begin(), layout_.pi_w.end());
  weights.insert(weights.end(), layout_.v_w.begin(), layout_.v_w.end());
  if (layout_.aux_w >= 0) weights.push_back(layout_.aux_w);
  for (int index : weights) {
    const ParamTensor& t = layout_.tensors[index];
    const long rows = t.shape[0], cols = t.shape[1];
    const float* from = params + t.offset;
    float* to = out + t.offset;
    constexpr long kTile = 16;  // tiles that stay in cache: a plain loop strides every write
    for (long r0 = 0; r0 < rows; r0 += kTile) {
      for (long c0 = 0; c0 < cols; c0 += kTile) {
        for (long r = r0; r < std::min(rows, r0 + kTile); ++r) {
          for (long c = c0; c < std::min(cols, c0 + kTile); ++c) {
            to[c * rows + r] = from[r * cols + c];
          }
        }
      }
    }
  }
}

void ActorCritic::times_weights(int m, int w, const float* params, const float* transposed,
                                const float* in, int ld_in, float beta, float* out,
                                int ld_out) const {
  const ParamTensor& t = layout_.tensors[w];
  const int rows = static_cast<int>(t.shape[0]), cols = static_cast<int>(t.shape[1]);
  if (transposed != nullptr) {
    gemm(false, false, m, rows, cols, 1.0f, in, ld_in, transposed + t.offset, rows, beta, out,
         ld_out);
  } else {
    gemm(false, true, m, rows, cols, 1.0f, in, ld_in, params + t.offset, cols, beta, out, ld_out);
  }
}

void ActorCritic::mlp_forward(const float* params, const float* transposed,
                              const std::vector<int>& w, const std::vector<int>& b,
                              const std::vector<int>& widths, int out, int begin, int end,
                              const Workspace& ws_in, std::vector<std::vector<float>>* act,
                              float* result) const {
  const Kernels& k = kernels();
  const int m = end - begin;
  int in_width = shape_.features();
  const float* in = ws_in.features.data() + static_cast<size_t>(begin) * in_width;
  for (size_t l = 0; l <= widths.size(); ++l) {
    const bool output = l == widths.size();
    const int width = output ? out : widths[l];
    float* z = (output ? result : (*act)[l].data()) + static_cast<size_t>(begin) * width;
    times_weights(m, w[l], params, transposed, in, in_width, 0.0f, z, width);
    k.add_rows(z, tensor(params, b[l]), m, width, width);
    if (!output) k.activate(z, static_cast<size_t>(m) * width, shape_.tanh);
    in = z;
    in_width = width;
  }
}

void ActorCritic::forward(const float* params, const float* obs, const float* mask, int batch,
                          Workspace* ws, bool with_value, const float* transposed) const {
  ws->resize(shape_, batch);
  forward_rows(params, obs, mask, 0, batch, ws, with_value, transposed);
}

void ActorCritic::forward_rows(const float* params, const float* obs, const float* mask, int begin,
                               int end, Workspace* ws, bool with_value,
                               const float* transposed) const {
  const Kernels& k = kernels();
  const int T = shape_.rows, F = shape_.row_size, H = shape_.hidden, G = 4 * H;
  const int B = ws->batch, m = end - begin;
  if (m <= 0) return;
  const bool whole = m == B;  // then each product covers every step at once
  // The rows time-major, so that each step's inputs and states are contiguous.
  for (int b = begin; b < end; ++b) {
    for (int t = 0; t < T; ++t) {
      std::copy_n(obs + (static_cast<size_t>(b) * T + t) * F, F,
                  ws->x.data() + (static_cast<size_t>(t) * B + b) * F);
      ws->keep[static_cast<size_t>(t) * B + b] =
          mask == nullptr || mask[static_cast<size_t>(b) * T + t] > 0.5f ? 1.0f : 0.0f;
    }
  }
  // Input projections of every row, plus both biases.
  float* gates = ws->gates.data();
  for (int t = 0; t < (whole ? 1 : T); ++t) {
    const size_t row = static_cast<size_t>(t) * B + begin;
    const int rows = whole ? T * B : m;
    times_weights(rows, layout_.w_ih, params, transposed, ws->x.data() + row * F, F, 0.0f,
                  gates + row * G, G);
    k.add_rows(gates + row * G, tensor(params, layout_.b_ih), rows, G, G);
    k.add_rows(gates + row * G, tensor(params, layout_.b_hh), rows, G, G);
  }
  const size_t state = static_cast<size_t>(B) * H;
  const size_t first = static_cast<size_t>(begin) * H;  // the range's rows in a (B, H) block
  std::fill_n(ws->h.data() + first, static_cast<size_t>(m) * H, 0.0f);
  std::fill_n(ws->c.data() + first, static_cast<size_t>(m) * H, 0.0f);
  for (int t = 0; t < T; ++t) {
    float* g = gates + (static_cast<size_t>(t) * B + begin) * G;
    const float* h = ws->h.data() + t * state + first;
    times_weights(m, layout_.w_hh, params, transposed, h, H, 1.0f, g, G);
    k.cell_forward(g, ws->c.data() + t * state + first, h,
                   ws->keep.data() + static_cast<size_t>(t) * B + begin, m, H,
                   ws->c.data() + (t + 1) * state + first, ws->h.data() + (t + 1) * state + first,
                   ws->tanh_c.data() + t * state + first);
  }
  if (shape_.aux_head) {  // r_prox of each row from the state after it
    const float bias = *tensor(params, layout_.aux_b);
    for (int t = 0; t < (whole ? 1 : T); ++t) {
      const size_t row = static_cast<size_t>(t) * B + begin;
      const int rows = whole ? T * B : m;
      times_weights(rows, layout_.aux_w, params, transposed, ws->h.data() + state + row * H, H,
                    0.0f, ws->aux.data() + row, 1);
      for (int r = 0; r < rows; ++r) ws->aux[row + r] += bias;
    }
  }
  // Features: the last hidden state and o_0 of the last (closest) row.
  const int nf = shape_.features();
  for (int b = begin; b < end; ++b) {
    float* f = ws->features.data() + static_cast<size_t>(b) * nf;
    std::copy_n(ws->h.data() + T * state + static_cast<size_t>(b) * H, H, f);
    std::copy_n(obs + (static_cast<size_t>(b) * T + (T - 1)) * F, shape_.robot_part, f + H);
  }
  mlp_forward(params, transposed, layout_.pi_w, layout_.pi_b, shape_.policy_layers, kActionSize,
              begin, end, *ws, &ws->pi_act, ws->mean.data());
  if (!with_value) return;
  mlp_forward(params, transposed, layout_.v_w, layout_.v_b, shape_.value_layers, 1, begin, end, *ws,
              &ws->v_act, ws->value.data());
}

void ActorCritic::mlp_backward(const float* params, const std::vector<int>& w,
                               const std::vector<int>& widths, int out, int begin, int end,
                               const std::vector<std::vector<float>>& act, const float* d_out,
                               std::vector<std::vector<float>>* delta, Workspace* ws,
                               float beta_features) const {
  const Kernels& k = kernels();
  const int nf = shape_.features(), m = end - begin;
  const size_t first = begin;
  int width = out;
  std::copy_n(d_out + first * out, static_cast<size_t>(m) * out,
              delta->back().data() + first * out);
  for (int l = static_cast<int>(widths.size()); l > 0; --l) {
    const int in_width = widths[l - 1];
    float* d_in = (*delta)[l - 1].data() + first * in_width;
    gemm(false, false, m, in_width, width, 1.0f, (*delta)[l].data() + first * width, width,
         tensor(params, w[l]), in_width, 0.0f, d_in, in_width);
    k.activation_grad(d_in, act[l - 1].data() + first * in_width, static_cast<size_t>(m) * in_width,
                      shape_.tanh);
    width = in_width;
  }
  gemm(false, false, m, nf, width, 1.0f, (*delta)[0].data() + first * width, width,
       tensor(params, w[0]), nf, beta_features, ws->d_features.data() + first * nf, nf);
}

void ActorCritic::backward(const float* params, const float* d_mean, const float* d_value,
                           Workspace* ws, float* grad, const float* d_aux) const {
  backward_rows(params, d_mean, d_value, d_aux, 0, ws->batch, ws);
  for (int p = 0; p < weight_pieces(); ++p) weight_gradient(p, *ws, grad, /*accumulate=*/true);
}

void ActorCritic::backward_rows(const float* params, const float* d_mean, const float* d_value,
                                const float* d_aux, int begin, int end, Workspace* ws) const {
  const Kernels& k = kernels();
  const int T = shape_.rows, H = shape_.hidden, G = 4 * H, B = ws->batch, m = end - begin;
  if (m <= 0) return;
  mlp_backward(params, layout_.pi_w, shape_.policy_layers, kActionSize, begin, end, ws->pi_act,
               d_mean, &ws->pi_delta, ws, 0.0f);
  mlp_backward(params, layout_.v_w, shape_.value_layers, 1, begin, end, ws->v_act, d_value,
               &ws->v_delta, ws, 1.0f);
  // Back through the LSTM, last row first.
  const int nf = shape_.features();
  const size_t state = static_cast<size_t>(B) * H, first = static_cast<size_t>(begin) * H;
  float* dh = ws->dh.data() + first;
  float* dh_next = ws->dh_next.data() + first;
  float* dc = ws->dc.data() + first;
  for (int b = 0; b < m; ++b) {
    std::copy_n(ws->d_features.data() + static_cast<size_t>(begin + b) * nf, H,
                dh + static_cast<size_t>(b) * H);
  }
  std::fill_n(dc, static_cast<size_t>(m) * H, 0.0f);
  const float* w_hh = tensor(params, layout_.w_hh);
  const bool aux = shape_.aux_head;
  const float* w_aux = aux ? tensor(params, layout_.aux_w) : nullptr;
  for (int t = T - 1; t >= 0; --t) {
    const size_t row = static_cast<size_t>(t) * B + begin;
    const float* keep = ws->keep.data() + row;
    if (aux) {  // the aux head read h[t + 1]
      for (int b = 0; b < m; ++b) {
        const float d = d_aux != nullptr ? d_aux[row + b] : 0.0f;
        ws->d_aux[row + b] = d;
        for (int j = 0; j < H; ++j) dh[static_cast<size_t>(b) * H + j] += d * w_aux[j];
      }
    }
    float* dg = ws->d_gates.data() + row * G;
    k.cell_backward(ws->gates.data() + row * G, ws->c.data() + t * state + first,
                    ws->tanh_c.data() + t * state + first, keep, m, H, dh, dc, dg);
    if (t == 0) break;  // h[0] is the constant 0
    gemm(false, false, m, H, G, 1.0f, dg, G, w_hh, H, 0.0f, dh_next, H);
    for (int b = 0; b < m; ++b) {  // a padding row passed h through unchanged
      if (keep[b] > 0.5f) continue;
      std::copy_n(dh + static_cast<size_t>(b) * H, H, dh_next + static_cast<size_t>(b) * H);
    }
    std::swap(dh, dh_next);
  }
}

void ActorCritic::weight_gradient(int index, const Workspace& ws, float* grad,
                                  bool accumulate) const {
  const Kernels& k = kernels();
  const Piece& p = pieces_[index];
  const int T = shape_.rows, F = shape_.row_size, H = shape_.hidden, G = 4 * H, B = ws.batch;
  const int rows = p.row_end - p.row_begin;
  const float beta = accumulate ? 1.0f : 0.0f;
  // dW[rows] = d[:, rows]^T in over the samples (k of them); the bias's rows the column sums.
  auto product = [&](const float* d, int ld_d, const float* in, int in_width, int samples,
                     int w_index, int b_index) {
    gemm(true, false, rows, in_width, samples, 1.0f, d + p.row_begin, ld_d, in, in_width, beta,
         tensor(grad, w_index) + static_cast<size_t>(p.row_begin) * in_width, in_width);
    if (b_index < 0) return;
    float* bias = tensor(grad, b_index) + p.row_begin;
    if (!accumulate) std::fill_n(bias, rows, 0.0f);
    k.add_column_sums(d + p.row_begin, samples, rows, ld_d, bias);
  };
  switch (p.kind) {
    case Piece::Kind::kLstmInput: {
      product(ws.d_gates.data(), G, ws.x.data(), F, T * B, layout_.w_ih, layout_.b_ih);
      float* b_hh = tensor(grad, layout_.b_hh) + p.row_begin;  // the same sums as b_ih's
      if (!accumulate) std::fill_n(b_hh, rows, 0.0f);
      k.add_column_sums(ws.d_gates.data() + p.row_begin, T * B, rows, G, b_hh);
      break;
    }
    case Piece::Kind::kLstmRecurrent:  // the state before each step: h[0 .. T)
      product(ws.d_gates.data(), G, ws.h.data(), H, T * B, layout_.w_hh, -1);
      break;
    case Piece::Kind::kAux:  // the state after each step: h[1 .. T]
      product(ws.d_aux.data(), 1, ws.h.data() + static_cast<size_t>(B) * H, H, T * B, layout_.aux_w,
              layout_.aux_b);
      break;
    case Piece::Kind::kPolicy:
    case Piece::Kind::kValue: {
      const bool pi = p.kind == Piece::Kind::kPolicy;
      const std::vector<int>& widths = pi ? shape_.policy_layers : shape_.value_layers;
      const auto& act = pi ? ws.pi_act : ws.v_act;
      const auto& delta = pi ? ws.pi_delta : ws.v_delta;
      const int l = p.layer;
      const int width = l == static_cast<int>(widths.size()) ? (pi ? kActionSize : 1) : widths[l];
      const float* in = l == 0 ? ws.features.data() : act[l - 1].data();
      const int in_width = l == 0 ? shape_.features() : widths[l - 1];
      product(delta[l].data(), width, in, in_width, B, (pi ? layout_.pi_w : layout_.v_w)[l],
              (pi ? layout_.pi_b : layout_.v_b)[l]);
      break;
    }
  }
}

}  // namespace sinav::nn
