#include "rl/ppo.h"

#include <cmath>
#include <numeric>
#include <thread>

namespace sinav::rl {

LossTerms ppo_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                   const torch::Tensor& advantages, const torch::Tensor& values,
                   const torch::Tensor& returns, const torch::Tensor& entropy,
                   const PpoConfig& config) {
  torch::Tensor adv = advantages;
  if (config.normalize_advantage && adv.size(0) > 1) {
    adv = (adv - adv.mean()) / (adv.std() + 1e-8);
  }
  const torch::Tensor log_ratio = log_prob - old_log_prob;
  const torch::Tensor ratio = torch::exp(log_ratio);
  const double clip = config.clip_range;
  const torch::Tensor surrogate =
      torch::min(adv * ratio, adv * torch::clamp(ratio, 1.0 - clip, 1.0 + clip));
  LossTerms t;
  t.policy_loss = -surrogate.mean();
  t.value_loss = torch::mse_loss(values, returns);
  t.entropy_loss = -entropy.mean();
  t.loss = t.policy_loss + config.ent_coef * t.entropy_loss + config.vf_coef * t.value_loss;
  {
    torch::NoGradGuard no_grad;
    t.approx_kl = ((ratio - 1.0) - log_ratio).mean();
    t.clip_fraction = ((ratio - 1.0).abs() > clip).to(torch::kFloat).mean();
  }
  return t;
}

Ppo::Ppo(ActorCritic model, const PpoConfig& config, int threads)
    : model_(std::move(model)), config_(config), threads_(std::max(1, threads)) {
  no_norm_config_ = config;
  no_norm_config_.normalize_advantage = false;
  params_ = model_->parameters();
  optimizer_ = std::make_unique<torch::optim::Adam>(
      params_, torch::optim::AdamOptions(config.learning_rate).eps(1e-5));
}

namespace {

RolloutTensors view_rollout(const nn::RolloutView& buf) {
  const int64_t n = buf.size;
  RolloutTensors r;
  for (int64_t i = 0; i < n * buf.rows && r.all_real; ++i) r.all_real = buf.mask[i] > 0.5f;
  auto f32 = torch::TensorOptions().dtype(torch::kFloat);
  auto view = [&](const float* v, std::vector<int64_t> shape) {
    return torch::from_blob(const_cast<float*>(v), shape, f32);
  };
  r.obs = view(buf.obs, {n, buf.rows, buf.row_size});
  r.mask = view(buf.mask, {n, buf.rows});
  r.actions = view(buf.actions, {n, 2});
  r.old_log_prob = view(buf.log_probs, {n});
  r.advantages = view(buf.advantages, {n});
  r.returns = view(buf.returns, {n});
  return r;
}

// Fisher-Yates over 0..n-1 with the run's generator.
void shuffle(std::vector<int64_t>* perm, Rng& rng) {
  std::iota(perm->begin(), perm->end(), 0);
  for (int64_t i = static_cast<int64_t>(perm->size()) - 1; i > 0; --i) {
    std::swap((*perm)[i], (*perm)[rng.below(static_cast<uint64_t>(i + 1))]);
  }
}

// The update's statistics: the minibatches' means, and whether everything stayed finite.
UpdateStats summarize(const std::vector<torch::Tensor>& stats, double grad_norm_sum,
                      const nn::RolloutView& buf, const std::vector<torch::Tensor>& params) {
  const torch::Tensor mean = torch::stack(stats).mean(0);
  auto m = mean.accessor<float, 1>();
  UpdateStats s;
  s.policy_loss = m[0];
  s.value_loss = m[1];
  s.entropy = m[2];
  s.approx_kl = m[3];
  s.clip_fraction = m[4];
  s.grad_norm = grad_norm_sum / static_cast<double>(stats.size());
  s.explained_variance = nn::explained_variance(buf.values, buf.returns, buf.size);
  s.finite = std::isfinite(s.policy_loss) && std::isfinite(s.value_loss) &&
             std::isfinite(s.entropy) && std::isfinite(s.grad_norm);
  for (const auto& p : params) {
    if (!s.finite) break;
    if (!torch::isfinite(p).all().item<bool>()) s.finite = false;
  }
  return s;
}

}  // namespace

torch::Tensor Ppo::minibatch_step(const RolloutTensors& r, const torch::Tensor& index,
                                  double* grad_norm_sum) {
  const int64_t len = index.size(0);
  torch::Tensor mb_adv = r.advantages.index_select(0, index);
  if (config_.normalize_advantage && len > 1) {
    mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8);  // over the whole minibatch
  }
  // The minibatch loss is a mean, so it splits into parts (one per thread) whose gradients,
  // weighted by their share, add up to the full gradient. Summed in a fixed order:
  // deterministic for a given thread count.
  const int parts = len >= 2 * threads_ ? threads_ : 1;
  std::vector<std::vector<torch::Tensor>> grads(parts);
  std::vector<torch::Tensor> part_stats(parts);
  std::vector<double> weight(parts);
  auto run_part = [&](int p) {
    const int64_t b = len * p / parts, e = len * (p + 1) / parts;
    const torch::Tensor idx = index.slice(0, b, e);
    const torch::Tensor mb_obs = r.obs.index_select(0, idx);
    const torch::Tensor mb_mask = r.all_real ? torch::Tensor() : r.mask.index_select(0, idx);
    ActionEvaluation ev =
        model_->evaluate_actions(mb_obs, mb_mask, r.actions.index_select(0, idx), r.all_real);
    LossTerms t = ppo_loss(ev.log_prob, r.old_log_prob.index_select(0, idx), mb_adv.slice(0, b, e),
                           ev.value, r.returns.index_select(0, idx), ev.entropy, no_norm_config_);
    weight[p] = static_cast<double>(e - b) / static_cast<double>(len);
    grads[p] = torch::autograd::grad({t.loss}, params_);
    part_stats[p] = torch::stack({t.policy_loss.detach(), t.value_loss.detach(),
                                  -t.entropy_loss.detach(), t.approx_kl, t.clip_fraction}) *
                    weight[p];
  };
  if (parts == 1) {
    run_part(0);
  } else {
    std::vector<std::thread> workers;
    for (int p = 1; p < parts; ++p) workers.emplace_back(run_part, p);
    run_part(0);
    for (auto& w : workers) w.join();
  }
  {
    torch::NoGradGuard no_grad;
    for (size_t i = 0; i < params_.size(); ++i) {
      torch::Tensor g = parts == 1 ? grads[0][i] : grads[0][i] * weight[0];
      for (int p = 1; p < parts; ++p) g = g + grads[p][i] * weight[p];
      params_[i].mutable_grad() = g;
    }
  }
  if (hook_) hook_(params_);
  *grad_norm_sum += torch::nn::utils::clip_grad_norm_(params_, config_.max_grad_norm);
  optimizer_->step();
  torch::Tensor st = part_stats[0];
  for (int p = 1; p < parts; ++p) st = st + part_stats[p];
  return st;
}

UpdateStats Ppo::update(const nn::RolloutView& buf, Rng& rng) {
  const RolloutTensors rollout = view_rollout(buf);
  const int64_t n = buf.size, bs = config_.batch_size;
  std::vector<int64_t> perm(n);
  std::vector<torch::Tensor> stats;  // (policy, value, entropy, kl, clip) per minibatch
  double grad_norm_sum = 0.0;
  model_->train();
  for (int epoch = 0; epoch < config_.n_epochs; ++epoch) {
    shuffle(&perm, rng);
    for (int64_t start = 0; start < n; start += bs) {
      const int64_t len = std::min(bs, n - start);
      const torch::Tensor index = torch::from_blob(perm.data() + start, {len}, torch::kLong);
      stats.push_back(minibatch_step(rollout, index, &grad_norm_sum));
    }
  }
  return summarize(stats, grad_norm_sum, buf, params_);
}

}  // namespace sinav::rl
