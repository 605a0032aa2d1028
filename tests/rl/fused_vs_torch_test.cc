// The fused actor-critic and PPO gradient (src/nn) against libtorch autograd on the same
// parameters and random batches: outputs to 1e-5, every parameter tensor's gradient to a relative
// error of 1e-4 (issue: fused back end verified against libtorch), with one thread and with the
// minibatch shared by two. ctest runs it once more on each narrower kernel path (SINAV_NN_ISA).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "nn/actor_critic.h"
#include "nn/isa.h"
#include "nn/ppo_update.h"
#include "rl/policy.h"
#include "rl/ppo.h"

namespace sinav::rl {
namespace {

constexpr int kRows = 7, kRow = 88;

nn::NetShape shape_of(const PolicyConfig& pc) {
  nn::NetShape s;
  s.rows = kRows;
  s.row_size = kRow;
  s.hidden = pc.lstm_hidden;
  s.policy_layers = pc.policy_layers;
  s.value_layers = pc.value_layers;
  s.tanh = pc.activation == Activation::kTanh;
  return s;
}

// Copies the torch model's tensors into the fused layout, by name.
std::vector<float> flat_params(ActorCritic& model, const nn::ParamLayout& layout) {
  std::vector<float> out(layout.total);
  auto named = model->named_parameters();
  for (const nn::ParamTensor& t : layout.tensors) {
    const torch::Tensor* p = named.find(t.name);
    EXPECT_NE(p, nullptr) << t.name;
    if (p == nullptr) continue;
    const torch::Tensor c = p->detach().contiguous();
    EXPECT_EQ(static_cast<size_t>(c.numel()), t.size) << t.name;
    std::copy_n(c.data_ptr<float>(), t.size, out.data() + t.offset);
  }
  return out;
}

struct Batch {
  int n = 64;
  std::vector<float> obs, mask, actions, log_probs, advantages, returns, values;
  nn::RolloutView view() const {
    nn::RolloutView v;
    v.size = n;
    v.rows = kRows;
    v.row_size = kRow;
    v.obs = obs.data();
    v.mask = mask.data();
    v.actions = actions.data();
    v.log_probs = log_probs.data();
    v.advantages = advantages.data();
    v.returns = returns.data();
    v.values = values.data();
    return v;
  }
};

// Random observations (padding rows in front of some samples hold garbage), actions near the
// model's means, old log-probs that put some ratios outside the clip range.
Batch make_batch(ActorCritic& model, bool padded, uint64_t seed) {
  torch::manual_seed(seed);
  Batch b;
  torch::Tensor obs = torch::randn({b.n, kRows, kRow}) * 2.0;
  torch::Tensor mask = torch::ones({b.n, kRows});
  if (padded) {
    for (int i = 0; i < b.n; i += 3) {
      const int pad = 1 + i % (kRows - 1);
      obs.index_put_({i, torch::indexing::Slice(0, pad)}, 50.0f);
      mask.index_put_({i, torch::indexing::Slice(0, pad)}, 0.0f);
    }
  }
  torch::Tensor mean;
  {
    torch::NoGradGuard g;
    mean = model->forward(obs, mask, false).mean;
  }
  const torch::Tensor actions = mean + torch::randn({b.n, 2}) * 0.4;
  torch::Tensor logp;
  {
    torch::NoGradGuard g;
    logp = gaussian_log_prob(actions, mean, model->log_std());
  }
  const torch::Tensor old = logp + torch::randn({b.n}) * 0.3;
  auto to_vec = [](const torch::Tensor& t) {
    const torch::Tensor c = t.contiguous();
    return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  };
  b.obs = to_vec(obs);
  b.mask = to_vec(mask);
  b.actions = to_vec(actions);
  b.log_probs = to_vec(old);
  b.advantages = to_vec(torch::randn({b.n}) * 3.0 + 0.5);
  b.returns = to_vec(torch::randn({b.n}) * 2.0);
  b.values = std::vector<float>(b.n, 0.0f);
  return b;
}

double relative_error(const float* a, const float* b, size_t n) {
  double diff = 0.0, norm = 0.0;
  for (size_t i = 0; i < n; ++i) {
    diff += (static_cast<double>(a[i]) - b[i]) * (static_cast<double>(a[i]) - b[i]);
    norm += static_cast<double>(b[i]) * b[i];
  }
  return std::sqrt(diff) / std::max(std::sqrt(norm), 1e-30);
}

void compare(const PolicyConfig& pc, bool padded, uint64_t seed) {
  torch::manual_seed(seed);
  ActorCritic model(pc, kRow);
  // Move log_std off its initial value so its gradient terms are general.
  {
    torch::NoGradGuard g;
    model->named_parameters()["log_std"].copy_(torch::tensor({-0.7f, -1.2f}));
  }
  const nn::ActorCritic net(shape_of(pc));
  const std::vector<float> params = flat_params(model, net.layout());
  const Batch batch = make_batch(model, padded, seed + 1);

  // Forward.
  const torch::Tensor obs =
      torch::from_blob(const_cast<float*>(batch.obs.data()), {batch.n, kRows, kRow});
  const torch::Tensor mask = torch::from_blob(const_cast<float*>(batch.mask.data()), {batch.n, kRows});
  nn::Workspace ws;
  net.forward(params.data(), batch.obs.data(), batch.mask.data(), batch.n, &ws);
  {
    torch::NoGradGuard g;
    const PolicyOutput out = model->forward(obs, mask, false);
    EXPECT_LT(relative_error(ws.mean.data(), out.mean.contiguous().data_ptr<float>(), 2 * batch.n),
              1e-5);
    EXPECT_LT(relative_error(ws.value.data(), out.value.contiguous().data_ptr<float>(), batch.n),
              1e-5);
  }

  // The PPO minibatch gradient.
  PpoConfig cfg;
  cfg.ent_coef = 0.01;  // exercise the entropy term too
  std::vector<int64_t> index(batch.n);
  std::iota(index.begin(), index.end(), 0);
  nn::PpoUpdate update(net, cfg, nullptr);
  std::vector<float> grad(net.num_params());
  const nn::UpdateStats s =
      update.minibatch_gradient(batch.view(), index.data(), batch.n, params.data(), grad.data());

  const torch::Tensor actions =
      torch::from_blob(const_cast<float*>(batch.actions.data()), {batch.n, 2});
  const torch::Tensor old = torch::from_blob(const_cast<float*>(batch.log_probs.data()), {batch.n});
  const torch::Tensor adv =
      torch::from_blob(const_cast<float*>(batch.advantages.data()), {batch.n});
  const torch::Tensor ret = torch::from_blob(const_cast<float*>(batch.returns.data()), {batch.n});
  ActionEvaluation ev = model->evaluate_actions(obs, mask, actions, false);
  LossTerms t = ppo_loss(ev.log_prob, old, adv, ev.value, ret, ev.entropy, cfg);
  model->zero_grad();
  t.loss.backward();
  EXPECT_NEAR(s.policy_loss, t.policy_loss.item<double>(), 1e-5);
  EXPECT_NEAR(s.value_loss, t.value_loss.item<double>(), 1e-4 * std::fabs(t.value_loss.item<double>()));
  EXPECT_NEAR(s.clip_fraction, t.clip_fraction.item<double>(), 1e-9);
  EXPECT_GT(s.clip_fraction, 0.0);  // the case of clipped samples is covered
  EXPECT_LT(s.clip_fraction, 1.0);

  // The same gradient with the minibatch shared by two threads (its samples in two ranges, the
  // weight gradients in pieces).
  ThreadPool two(2);
  nn::PpoUpdate shared(net, cfg, &two);
  std::vector<float> grad2(net.num_params());
  shared.minibatch_gradient(batch.view(), index.data(), batch.n, params.data(), grad2.data());

  const std::string kernels = nn::describe_kernels();
  auto named = model->named_parameters();
  double worst = 0.0;
  for (const nn::ParamTensor& pt : net.layout().tensors) {
    const torch::Tensor g = named[pt.name].grad().contiguous();
    ASSERT_TRUE(g.defined()) << pt.name;
    for (const std::vector<float>* fused : {&grad, &grad2}) {
      const double err = relative_error(fused->data() + pt.offset, g.data_ptr<float>(), pt.size);
      EXPECT_LT(err, 1e-4) << pt.name << (padded ? " (padded)" : "")
                           << (fused == &grad2 ? ", two threads" : "") << ", " << kernels;
      worst = std::max(worst, err);
    }
  }
  std::printf("%s: worst relative gradient error %.2g\n", kernels.c_str(), worst);
}

TEST(FusedVsTorch, PaperNetworkGradientsMatch) { compare(PolicyConfig{}, false, 11); }

TEST(FusedVsTorch, PaddedRowsGradientsMatch) { compare(PolicyConfig{}, true, 21); }

TEST(FusedVsTorch, TanhAndOtherWidthsGradientsMatch) {
  PolicyConfig pc;
  pc.activation = Activation::kTanh;
  pc.lstm_hidden = 16;
  pc.policy_layers = {32};
  pc.value_layers = {24, 8, 12};
  compare(pc, true, 31);
}

}  // namespace
}  // namespace sinav::rl
