#include "nn/ppo_update.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "nn/gaussian.h"

namespace sinav::nn {
namespace {


}  // namespace

struct PpoUpdate::Part {
  Workspace ws;
  std::vector<float> obs, mask, d_mean, d_value, d_aux, grad;
  double policy_loss = 0, value_loss = 0, approx_kl = 0, clip_fraction = 0, aux_loss = 0;
};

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

// The sum of squares of x[0, n): eight running sums in a fixed order (vectorisable, and the same
// on every run).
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

// Adam on elements [0, n) of one slice, the gradient scaled by `clip` first.
void adam_range(const float* __restrict grad, float* __restrict params, float* __restrict m,
                float* __restrict v, size_t n, float clip, float step_size, float bias2_sqrt,
                float eps) {
  constexpr float b1 = 0.9f, b2 = 0.999f;
  const float one_b1 = static_cast<float>(1.0 - 0.9), one_b2 = static_cast<float>(1.0 - 0.999);
  for (size_t i = 0; i < n; ++i) {
    const float g = grad[i] * clip;
    m[i] = m[i] * b1 + g * one_b1;
    v[i] = v[i] * b2 + one_b2 * g * g;
    const float denom = std::sqrt(v[i]) / bias2_sqrt + eps;
    params[i] = params[i] - step_size * (m[i] / denom);
  }
}

// Runs fn(begin, end, slice) on contiguous slices of [0, n) (slice < pool threads).
void for_slices(ThreadPool* pool, size_t n, const std::function<void(size_t, size_t, int)>& fn) {
  const int slices = pool != nullptr ? pool->num_threads() : 1;
  if (slices == 1) {
    fn(0, n, 0);
    return;
  }
  pool->parallel_for(slices, [&](int begin, int end, int) {
    for (int s = begin; s < end; ++s) fn(n * s / slices, n * (s + 1) / slices, s);
  });
}

}  // namespace

double clip_and_adam_step(const PpoConfig& config, double eps, const float* grad, float* params,
                          AdamState* s, ThreadPool* pool) {
  const size_t n = s->exp_avg.size();
  std::vector<double> partial(pool != nullptr ? pool->num_threads() : 1, 0.0);
  for_slices(pool, n, [&](size_t b, size_t e, int slice) {
    partial[slice] = sum_of_squares(grad + b, e - b);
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
    adam_range(grad + b, params + b, s->exp_avg.data() + b, s->exp_avg_sq.data() + b, e - b, clip,
               step_size, bias2_sqrt, static_cast<float>(eps));
  });
  return norm;
}

PpoUpdate::PpoUpdate(const ActorCritic& net, const PpoConfig& config, ThreadPool* pool)
    : net_(net), config_(config), pool_(pool) {
  const int threads = pool_ != nullptr ? pool_->num_threads() : 1;
  for (int p = 0; p < threads; ++p) parts_.push_back(std::make_unique<Part>());
  grad_.assign(net_.num_params(), 0.0f);
}

PpoUpdate::~PpoUpdate() = default;

void PpoUpdate::run_part(const RolloutView& r, const int64_t* index, int begin, int end, int len,
                         const float* params, Part* part) {
  const int m = end - begin;
  const int rows = r.rows, row_size = r.row_size;
  const size_t obs_n = static_cast<size_t>(rows) * row_size;
  part->obs.resize(m * obs_n);
  part->mask.resize(static_cast<size_t>(m) * rows);
  for (int k = 0; k < m; ++k) {
    const int64_t i = index[begin + k];
    std::copy_n(r.obs + i * obs_n, obs_n, part->obs.data() + k * obs_n);
    std::copy_n(r.mask + i * rows, rows, part->mask.data() + static_cast<size_t>(k) * rows);
  }
  net_.forward(params, part->obs.data(), part->mask.data(), m, &part->ws);

  const ParamLayout& layout = net_.layout();
  const float* log_std = params + layout.tensors[layout.log_std].offset;
  const double ls[2] = {log_std[0], log_std[1]};
  const double sd[2] = {std::exp(ls[0]), std::exp(ls[1])};
  const double clip = config_.clip_range;
  const double inv_len = 1.0 / len;
  part->d_mean.assign(static_cast<size_t>(m) * kActionSize, 0.0f);
  part->d_value.assign(m, 0.0f);
  part->policy_loss = part->value_loss = part->approx_kl = part->clip_fraction = 0.0;
  double d_log_std[2] = {0.0, 0.0};
  for (int k = 0; k < m; ++k) {
    const int64_t i = index[begin + k];
    const float* mean = part->ws.mean.data() + static_cast<size_t>(k) * kActionSize;
    double z[2], log_prob = 0.0;
    for (int a = 0; a < kActionSize; ++a) {
      z[a] = (static_cast<double>(r.actions[i * kActionSize + a]) - mean[a]) / sd[a];
      log_prob += -0.5 * z[a] * z[a] - ls[a] - kLogSqrt2Pi;
    }
    const double log_ratio = log_prob - r.log_probs[i];
    const double ratio = std::exp(log_ratio);
    const double adv = normalized_adv_[begin + k];
    const double unclipped = adv * ratio;
    const double clipped = adv * std::clamp(ratio, 1.0 - clip, 1.0 + clip);
    part->policy_loss -= std::min(unclipped, clipped) * inv_len;
    // d(-min(...))/d log_prob: the unclipped term carries the gradient inside the clip range
    // (where both terms agree) and wherever it is the smaller one.
    const bool inside = ratio >= 1.0 - clip && ratio <= 1.0 + clip;
    const double d_log_prob = inside || unclipped < clipped ? -unclipped * inv_len : 0.0;
    for (int a = 0; a < kActionSize; ++a) {
      part->d_mean[static_cast<size_t>(k) * kActionSize + a] =
          static_cast<float>(d_log_prob * z[a] / sd[a]);
      d_log_std[a] += d_log_prob * (z[a] * z[a] - 1.0);
    }
    const double dv = static_cast<double>(part->ws.value[k]) - r.returns[i];
    part->value_loss += dv * dv * inv_len;
    part->d_value[k] = static_cast<float>(config_.vf_coef * 2.0 * dv * inv_len);
    part->approx_kl += ((ratio - 1.0) - log_ratio) * inv_len;
    part->clip_fraction += (std::fabs(ratio - 1.0) > clip ? 1.0 : 0.0) * inv_len;
  }
  // The entropy term, -ent_coef * mean(entropy), on this part's share of the minibatch.
  for (int a = 0; a < kActionSize; ++a) d_log_std[a] -= config_.ent_coef * m * inv_len;
  const bool aux = net_.shape().aux_head;
  if (aux) aux_loss_gradient(r, index, begin, m, part);

  part->grad.assign(net_.num_params(), 0.0f);
  net_.backward(params, part->d_mean.data(), part->d_value.data(), &part->ws, part->grad.data(),
                aux ? part->d_aux.data() : nullptr);
  float* g_log_std = part->grad.data() + layout.tensors[layout.log_std].offset;
  for (int a = 0; a < kActionSize; ++a) g_log_std[a] += static_cast<float>(d_log_std[a]);
}

void PpoUpdate::aux_loss_gradient(const RolloutView& r, const int64_t* index, int begin, int m,
                                  Part* part) const {
  // aux_r_prox * the mean over the minibatch's real rows of (prediction - r_prox)^2.
  const int rows = r.rows;
  part->d_aux.assign(static_cast<size_t>(rows) * m, 0.0f);
  part->aux_loss = 0.0;
  const double inv_rows = aux_real_rows_ > 0 ? 1.0 / aux_real_rows_ : 0.0;
  for (int k = 0; k < m; ++k) {
    const int64_t i = index[begin + k];
    for (int t = 0; t < rows; ++t) {
      if (r.mask[i * rows + t] < 0.5f) continue;
      const size_t at = static_cast<size_t>(t) * m + k;  // the workspace is time-major
      const double e = static_cast<double>(part->ws.aux[at]) - r.targets[i * rows + t];
      part->aux_loss += e * e * inv_rows;
      part->d_aux[at] = static_cast<float>(config_.aux_r_prox * 2.0 * e * inv_rows);
    }
  }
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
  const int threads = static_cast<int>(parts_.size());
  const int used = len >= 2 * threads ? threads : 1;
  auto run = [&](int p) {
    const int begin = static_cast<int>(static_cast<int64_t>(len) * p / used);
    const int end = static_cast<int>(static_cast<int64_t>(len) * (p + 1) / used);
    run_part(r, index, begin, end, len, params, parts_[p].get());
  };
  if (used > 1) {
    pool_->parallel_for(used, [&](int begin, int end, int) {
      for (int p = begin; p < end; ++p) run(p);
    });
  } else {
    run(0);
  }
  // The parts in a fixed order: the same sum whatever thread finished first.
  const size_t n = net_.num_params();
  for_slices(used > 1 ? pool_ : nullptr, n, [&](size_t b, size_t e, int) {
    std::copy(parts_[0]->grad.data() + b, parts_[0]->grad.data() + e, grad + b);
    for (int p = 1; p < used; ++p) {
      const float* g = parts_[p]->grad.data();
      for (size_t i = b; i < e; ++i) grad[i] += g[i];
    }
  });
  UpdateStats s;
  const ParamLayout& layout = net_.layout();
  const float* log_std = params + layout.tensors[layout.log_std].offset;
  for (int a = 0; a < kActionSize; ++a) s.entropy += 0.5 + kLogSqrt2Pi + log_std[a];
  for (int p = 0; p < used; ++p) {
    s.policy_loss += parts_[p]->policy_loss;
    s.value_loss += parts_[p]->value_loss;
    s.approx_kl += parts_[p]->approx_kl;
    s.clip_fraction += parts_[p]->clip_fraction;
    if (net_.shape().aux_head) s.aux_loss += parts_[p]->aux_loss;
  }
  return s;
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
      total.grad_norm += clip_and_adam_step(config_, 1e-5, grad_.data(), params, adam, pool_);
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
