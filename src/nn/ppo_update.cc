#include "nn/ppo_update.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "nn/gaussian.h"
#include "nn/kernels.h"

namespace sinav::nn {

double explained_variance(const float* values, const float* returns, int n) {
  if (n <= 0) return std::nan("");
  double mean_y = 0.0, mean_r = 0.0;
  for (int i = 0; i < n; ++i) {
    mean_y += returns[i];
    mean_r += static_cast<double>(returns[i]) - values[i];
  }
  mean_y /= n;
  mean_r /= n;
  double var_y = 0.0, var_r = 0.0;
  for (int i = 0; i < n; ++i) {
    const double y = returns[i], r = static_cast<double>(returns[i]) - values[i];
    var_y += (y - mean_y) * (y - mean_y);
    var_r += (r - mean_r) * (r - mean_r);
  }
  var_y /= n;
  var_r /= n;
  return var_y == 0.0 ? std::nan("") : 1.0 - var_r / var_y;
}

namespace {

// clip + Adam's slices: fixed, so that the norm's partial sums (and so every result) are the same
// on any thread count; enough of them for a few threads to share.
constexpr int kAdamSlices = 8;

// Runs fn(begin, end, slice) on kAdamSlices contiguous slices of [0, n).
void for_slices(ThreadPool* pool, size_t n, const std::function<void(size_t, size_t, int)>& fn) {
  auto run = [&](int s) { fn(n * s / kAdamSlices, n * (s + 1) / kAdamSlices, s); };
  if (pool == nullptr) {
    for (int s = 0; s < kAdamSlices; ++s) run(s);
  } else {
    pool->share(kAdamSlices, run);
  }
}

}  // namespace

double clip_and_adam_step(const PpoConfig& config, double eps, const float* grad, float* params,
                          AdamState* s, ThreadPool* pool) {
  const Kernels& k = kernels();
  const size_t n = s->exp_avg.size();
  double partial[kAdamSlices] = {};
  for_slices(pool, n, [&](size_t b, size_t e, int slice) {
    partial[slice] = k.sum_of_squares(grad + b, e - b);
  });
  double sq = 0.0;
  for (double p : partial) sq += p;
  const double norm = std::sqrt(sq);
  const double coef = config.max_grad_norm / (norm + 1e-6);
  const float clip = coef < 1.0 ? static_cast<float>(coef) : 1.0f;

  s->step += 1;
  const double bias1 = 1.0 - std::pow(0.9, static_cast<double>(s->step));
  const double bias2 = 1.0 - std::pow(0.999, static_cast<double>(s->step));
  const float step_size = static_cast<float>(config.learning_rate / bias1);
  const float bias2_sqrt = static_cast<float>(std::sqrt(bias2));
  for_slices(pool, n, [&](size_t b, size_t e, int) {
    k.adam(grad + b, params + b, s->exp_avg.data() + b, s->exp_avg_sq.data() + b, e - b, clip,
           step_size, bias2_sqrt, static_cast<float>(eps));
  });
  return norm;
}

PpoUpdate::PpoUpdate(const ActorCritic& net, const PpoConfig& config, ThreadPool* pool)
    : net_(net), config_(config), pool_(pool) {
  threads_ = pool_ != nullptr ? pool_->num_threads() : 1;
  grad_.assign(net_.num_params(), 0.0f);
}

PpoUpdate::~PpoUpdate() = default;

void PpoUpdate::run_range(const RolloutView& r, const int64_t* index, int begin, int end, int len,
                          const float* params) {
  const int rows = r.rows;
  const size_t obs_n = static_cast<size_t>(rows) * r.row_size;
  for (int k = begin; k < end; ++k) {
    const int64_t i = index[k];
    std::copy_n(r.obs + i * obs_n, obs_n, obs_.data() + k * obs_n);
    std::copy_n(r.mask + i * rows, rows, mask_.data() + static_cast<size_t>(k) * rows);
  }
  net_.forward_rows(params, obs_.data(), mask_.data(), begin, end, &ws_);

  const ParamLayout& layout = net_.layout();
  const float* log_std = params + layout.tensors[layout.log_std].offset;
  const double ls[2] = {log_std[0], log_std[1]};
  const double sd[2] = {std::exp(ls[0]), std::exp(ls[1])};
  const double clip = config_.clip_range;
  const double inv_len = 1.0 / len;
  for (int k = begin; k < end; ++k) {
    const int64_t i = index[k];
    SampleTerms& terms = terms_[k];
    const float* mean = ws_.mean.data() + static_cast<size_t>(k) * kActionSize;
    double z[2], log_prob = 0.0;
    for (int a = 0; a < kActionSize; ++a) {
      z[a] = (static_cast<double>(r.actions[i * kActionSize + a]) - mean[a]) / sd[a];
      log_prob += -0.5 * z[a] * z[a] - ls[a] - kLogSqrt2Pi;
    }
    const double log_ratio = log_prob - r.log_probs[i];
    const double ratio = std::exp(log_ratio);
    const double adv = normalized_adv_[k];
    const double unclipped = adv * ratio;
    const double clipped = adv * std::clamp(ratio, 1.0 - clip, 1.0 + clip);
    terms.policy_loss = -(std::min(unclipped, clipped) * inv_len);
    // d(-min(...))/d log_prob: the unclipped term carries the gradient inside the clip range
    // (where both terms agree) and wherever it is the smaller one.
    const bool inside = ratio >= 1.0 - clip && ratio <= 1.0 + clip;
    const double d_log_prob = inside || unclipped < clipped ? -unclipped * inv_len : 0.0;
    for (int a = 0; a < kActionSize; ++a) {
      d_mean_[static_cast<size_t>(k) * kActionSize + a] =
          static_cast<float>(d_log_prob * z[a] / sd[a]);
      terms.d_log_std[a] = d_log_prob * (z[a] * z[a] - 1.0);
    }
    const double dv = static_cast<double>(ws_.value[k]) - r.returns[i];
    terms.value_loss = dv * dv * inv_len;
    d_value_[k] = static_cast<float>(config_.vf_coef * 2.0 * dv * inv_len);
    terms.approx_kl = ((ratio - 1.0) - log_ratio) * inv_len;
    terms.clip_fraction = (std::fabs(ratio - 1.0) > clip ? 1.0 : 0.0) * inv_len;
  }
  const bool aux = net_.shape().aux_head;
  if (aux) aux_loss_gradient(r, index, begin, end, len);
  net_.backward_rows(params, d_mean_.data(), d_value_.data(), aux ? d_aux_.data() : nullptr, begin,
                     end, &ws_);
}

void PpoUpdate::aux_loss_gradient(const RolloutView& r, const int64_t* index, int begin, int end,
                                  int len) {
  // aux_r_prox * the mean over the minibatch's real rows of (prediction - r_prox)^2.
  const int rows = r.rows;
  const double inv_rows = aux_real_rows_ > 0 ? 1.0 / aux_real_rows_ : 0.0;
  for (int k = begin; k < end; ++k) {
    const int64_t i = index[k];
    for (int t = 0; t < rows; ++t) {
      const size_t at = static_cast<size_t>(t) * len + k;  // the workspace is time-major
      double& term = aux_terms_[static_cast<size_t>(k) * rows + t];
      d_aux_[at] = 0.0f;
      term = 0.0;
      if (r.mask[i * rows + t] < 0.5f) continue;
      const double e = static_cast<double>(ws_.aux[at]) - r.targets[i * rows + t];
      term = e * e * inv_rows;
      d_aux_[at] = static_cast<float>(config_.aux_r_prox * 2.0 * e * inv_rows);
    }
  }
}

void PpoUpdate::gradients(const RolloutView& r, const int64_t* index, int len, const float* params,
                          float* grad, int ranges, Way way) {
  // Round 1: forward, losses and deltas on ranges of samples.
  auto run = [&](int p) {
    const int begin = static_cast<int>(static_cast<int64_t>(len) * p / ranges);
    const int end = static_cast<int>(static_cast<int64_t>(len) * (p + 1) / ranges);
    run_range(r, index, begin, end, len, params);
  };
  // Round 2: the weight gradients, piece by piece, written over grad.
  auto weights = [&](int piece) { net_.weight_gradient(piece, ws_, grad, /*accumulate=*/false); };
  if (way == Way::kShared) {
    pool_->share(ranges, run);
    pool_->share(net_.weight_pieces(), weights);
    return;
  }
  if (way == Way::kOneRange) {
    run_range(r, index, 0, len, len, params);
  } else {
    for (int p = 0; p < ranges; ++p) run(p);
  }
  for (int p = 0; p < net_.weight_pieces(); ++p) weights(p);
}

UpdateStats PpoUpdate::sums(const float* params, float* grad, int len) const {
  UpdateStats s;
  const ParamLayout& layout = net_.layout();
  const float* log_std = params + layout.tensors[layout.log_std].offset;
  float* g_log_std = grad + layout.tensors[layout.log_std].offset;
  for (int a = 0; a < kActionSize; ++a) {
    s.entropy += 0.5 + kLogSqrt2Pi + log_std[a];
    double d = 0.0;
    for (int k = 0; k < len; ++k) d += terms_[k].d_log_std[a];
    // The entropy term, -ent_coef * mean(entropy): each sample's entropy grows by 1 per log_std.
    const double inv_len = 1.0 / len;
    d -= config_.ent_coef * len * inv_len;
    g_log_std[a] = static_cast<float>(d);
  }
  for (int k = 0; k < len; ++k) {
    s.policy_loss += terms_[k].policy_loss;
    s.value_loss += terms_[k].value_loss;
    s.approx_kl += terms_[k].approx_kl;
    s.clip_fraction += terms_[k].clip_fraction;
  }
  for (double term : aux_terms_) s.aux_loss += term;
  return s;
}

bool PpoUpdate::one_range_is_exact(const RolloutView& r, const int64_t* index, int len,
                                   const float* params, int ranges) {
  for (const auto& [seen, exact] : one_range_exact_) {
    if (seen == len) return exact;
  }
  std::vector<float> split(grad_.size()), whole(grad_.size());
  gradients(r, index, len, params, split.data(), ranges, Way::kItems);
  const UpdateStats a = sums(params, split.data(), len);
  gradients(r, index, len, params, whole.data(), 1, Way::kItems);
  const UpdateStats b = sums(params, whole.data(), len);
  const double sa[] = {a.policy_loss, a.value_loss, a.approx_kl, a.clip_fraction, a.aux_loss};
  const double sb[] = {b.policy_loss, b.value_loss, b.approx_kl, b.clip_fraction, b.aux_loss};
  const bool exact = std::memcmp(split.data(), whole.data(), split.size() * sizeof(float)) == 0 &&
                     std::memcmp(sa, sb, sizeof sa) == 0;
  one_range_exact_.emplace_back(len, exact);
  return exact;
}

UpdateStats PpoUpdate::minibatch_gradient(const RolloutView& r, const int64_t* index, int len,
                                          const float* params, float* grad) {
  if (net_.shape().aux_head) {
    if (r.targets == nullptr) throw std::invalid_argument("the aux head needs rollout targets");
    aux_real_rows_ = 0;
    for (int k = 0; k < len; ++k) {
      for (int t = 0; t < r.rows; ++t) aux_real_rows_ += r.mask[index[k] * r.rows + t] > 0.5f;
    }
  }
  // Advantages normalised over the whole minibatch (unbiased std, as torch's std()).
  normalized_adv_.resize(len);
  for (int k = 0; k < len; ++k) normalized_adv_[k] = r.advantages[index[k]];
  if (config_.normalize_advantage && len > 1) {
    double mean = 0.0;
    for (float a : normalized_adv_) mean += a;
    mean /= len;
    double sq = 0.0;
    for (float a : normalized_adv_) sq += (a - mean) * (a - mean);
    const double std = std::sqrt(sq / (len - 1));
    for (float& a : normalized_adv_) a = static_cast<float>((a - mean) / (std + 1e-8));
  }
  ws_.resize(net_.shape(), len);
  obs_.resize(static_cast<size_t>(len) * r.rows * r.row_size);
  mask_.resize(static_cast<size_t>(len) * r.rows);
  d_mean_.resize(static_cast<size_t>(len) * kActionSize);
  d_value_.resize(len);
  d_aux_.resize(net_.shape().aux_head ? static_cast<size_t>(len) * r.rows : 0);
  terms_.resize(len);
  aux_terms_.resize(net_.shape().aux_head ? static_cast<size_t>(len) * r.rows : 0);
  const int ranges = len >= 2 * threads_ ? threads_ : 1;
  if (ranges == 1) {
    last_solo_ = true;
    gradients(r, index, len, params, grad, 1, Way::kItems);
    return sums(params, grad, len);
  }
  const bool one_range = one_range_is_exact(r, index, len, params, ranges);
  const bool solo = site_.solo_next();
  const auto t0 = std::chrono::steady_clock::now();
  const Way alone = one_range ? Way::kOneRange : Way::kItems;
  gradients(r, index, len, params, grad, ranges, solo ? alone : Way::kShared);
  site_.record(solo, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  last_solo_ = solo;
  return sums(params, grad, len);
}

UpdateStats PpoUpdate::update(const RolloutView& r, Rng& rng, float* params, AdamState* adam) {
  const int64_t n = r.size;
  const size_t num_params = net_.num_params();
  if (adam->exp_avg.size() != num_params) {
    adam->exp_avg.assign(num_params, 0.0f);
    adam->exp_avg_sq.assign(num_params, 0.0f);
  }
  std::vector<int64_t> perm(n);
  const int64_t bs = config_.batch_size;
  UpdateStats total;
  int minibatches = 0;
  for (int epoch = 0; epoch < config_.n_epochs; ++epoch) {
    std::iota(perm.begin(), perm.end(), 0);
    for (int64_t i = n - 1; i > 0; --i) {
      std::swap(perm[i], perm[rng.below(static_cast<uint64_t>(i + 1))]);
    }
    for (int64_t start = 0; start < n; start += bs) {
      const int len = static_cast<int>(std::min(bs, n - start));
      const UpdateStats s = minibatch_gradient(r, perm.data() + start, len, params, grad_.data());
      if (hook_) hook_(grad_.data(), num_params);
      total.grad_norm += clip_and_adam_step(config_, 1e-5, grad_.data(), params, adam,
                                            last_solo_ ? nullptr : pool_);
      total.policy_loss += s.policy_loss;
      total.value_loss += s.value_loss;
      total.entropy += s.entropy;
      total.approx_kl += s.approx_kl;
      total.clip_fraction += s.clip_fraction;
      total.aux_loss += s.aux_loss;
      ++minibatches;
    }
  }
  const double k = minibatches > 0 ? 1.0 / minibatches : 0.0;
  total.policy_loss *= k;
  total.value_loss *= k;
  total.entropy *= k;
  total.approx_kl *= k;
  total.clip_fraction *= k;
  total.grad_norm *= k;
  total.aux_loss *= k;
  total.explained_variance = explained_variance(r.values, r.returns, r.size);
  total.finite = std::isfinite(total.policy_loss) && std::isfinite(total.value_loss) &&
                 std::isfinite(total.entropy) && std::isfinite(total.grad_norm);
  for (size_t i = 0; i < num_params && total.finite; ++i) {
    if (!std::isfinite(params[i])) total.finite = false;
  }
  return total;
}

}  // namespace sinav::nn
