// The torch back end and the conversions between rl::ActorCritic and nn's flat layout.
#include "rl/learner_torch.h"

#include <torch/torch.h>

#include <mutex>
#include <stdexcept>

#include "rl/policy.h"
#include "rl/ppo.h"

namespace sinav::rl {
namespace {

// The model's tensors in nn's layout, by name.
std::vector<float> to_flat(const ActorCritic& model, const nn::ParamLayout& layout) {
  std::vector<float> out(layout.total);
  auto named = model->named_parameters();
  for (const nn::ParamTensor& t : layout.tensors) {
    const torch::Tensor* p = named.find(t.name);
    if (p == nullptr || static_cast<size_t>(p->numel()) != t.size) {
      throw std::logic_error("nn layout and rl::ActorCritic disagree on " + t.name);
    }
    const torch::Tensor c = p->detach().contiguous();
    std::copy_n(c.data_ptr<float>(), t.size, out.data() + t.offset);
  }
  return out;
}

void from_flat(const std::vector<float>& flat, const nn::ParamLayout& layout, ActorCritic& model) {
  torch::NoGradGuard no_grad;
  auto named = model->named_parameters();
  for (const nn::ParamTensor& t : layout.tensors) {
    torch::Tensor* p = named.find(t.name);
    if (p == nullptr || static_cast<size_t>(p->numel()) != t.size) {
      throw std::logic_error("nn layout and rl::ActorCritic disagree on " + t.name);
    }
    p->copy_(torch::from_blob(const_cast<float*>(flat.data() + t.offset), p->sizes()));
  }
}

// libtorch's initialisers draw from its one global generator: two trainers built at once (sinav
// reproduce trains runs in parallel) would interleave their draws. One at a time, each run's
// initial parameters depend on its seed alone.
ActorCritic seeded_model(const ExperimentConfig& config) {
  static std::mutex global_generator;
  std::lock_guard<std::mutex> lock(global_generator);
  torch::manual_seed(config.train.seed);
  return ActorCritic(config.policy, config.env.observation.row_size());
}

PolicyModelInfo model_info_of(const ExperimentConfig& c) {
  PolicyModelInfo info;
  info.observation = c.env.observation;
  info.row_size = c.env.observation.row_size();
  info.kinematics = kinematics_name(c.env.scenario.sim.kinematics);
  info.reward_model = reward_model_name(c.env.reward_model);
  info.lstm_hidden = c.policy.lstm_hidden;
  return info;
}

class TorchLearner : public Learner {
 public:
  explicit TorchLearner(const ExperimentConfig& config)
      : layout_(nn::param_layout(net_shape(config))),
        rows_(config.env.observation.max_humans),
        model_(seeded_model(config)),
        ppo_(model_, config.ppo, config.train.threads) {}

  void act(const float* obs, const float* mask, int batch, float* mean, float* value) override {
    c10::InferenceMode guard;
    const int64_t rows = rows_, row = model_->row_size();
    const torch::Tensor o = torch::from_blob(const_cast<float*>(obs), {batch, rows, row});
    const torch::Tensor m = torch::from_blob(const_cast<float*>(mask), {batch, rows});
    bool real = true;
    for (int64_t i = 0; i < batch * rows && real; ++i) real = mask[i] > 0.5f;
    const PolicyOutput out = model_->forward(o, m, real);
    std::copy_n(out.mean.data_ptr<float>(), 2 * batch, mean);
    std::copy_n(out.value.data_ptr<float>(), batch, value);
  }

  std::array<float, 2> log_std() const override {
    const torch::Tensor& l = model_->log_std();
    return {l[0].item<float>(), l[1].item<float>()};
  }

  UpdateStats update(const nn::RolloutView& rollout, Rng& rng) override {
    return ppo_.update(rollout, rng);
  }

  LearnerState state() const override {
    LearnerState s;
    s.params = to_flat(model_, layout_);
    s.adam.exp_avg.assign(layout_.total, 0.0f);
    s.adam.exp_avg_sq.assign(layout_.total, 0.0f);
    auto named = model_->named_parameters();
    const auto& state = ppo_.optimizer().state();
    for (const nn::ParamTensor& t : layout_.tensors) {
      const torch::Tensor& p = *named.find(t.name);
      auto it = state.find(c10::guts::to_string(p.unsafeGetTensorImpl()));
      if (it == state.end()) continue;  // no step taken yet
      const auto& a = static_cast<const torch::optim::AdamParamState&>(*it->second);
      s.adam.step = a.step();
      std::copy_n(a.exp_avg().contiguous().data_ptr<float>(), t.size,
                  s.adam.exp_avg.data() + t.offset);
      std::copy_n(a.exp_avg_sq().contiguous().data_ptr<float>(), t.size,
                  s.adam.exp_avg_sq.data() + t.offset);
    }
    return s;
  }

  void set_state(const LearnerState& s) override {
    if (s.params.size() != layout_.total) {
      throw std::runtime_error("the saved network has " + std::to_string(s.params.size()) +
                               " parameters, this config's has " + std::to_string(layout_.total));
    }
    from_flat(s.params, layout_, model_);
    auto named = model_->named_parameters();
    auto& state = ppo_.optimizer().state();
    state.clear();
    if (s.adam.step == 0) return;
    for (const nn::ParamTensor& t : layout_.tensors) {
      const torch::Tensor& p = *named.find(t.name);
      auto a = std::make_unique<torch::optim::AdamParamState>();
      a->step(s.adam.step);
      a->exp_avg(torch::from_blob(const_cast<float*>(s.adam.exp_avg.data() + t.offset), p.sizes())
                     .clone());
      a->exp_avg_sq(
          torch::from_blob(const_cast<float*>(s.adam.exp_avg_sq.data() + t.offset), p.sizes())
              .clone());
      state[c10::guts::to_string(p.unsafeGetTensorImpl())] = std::move(a);
    }
  }

 private:
  nn::ParamLayout layout_;
  int64_t rows_;
  ActorCritic model_;
  Ppo ppo_;
};

}  // namespace

std::unique_ptr<Learner> make_torch_learner(const ExperimentConfig& config) {
  return std::make_unique<TorchLearner>(config);
}

namespace {

// The layout of the policy itself (the aux head, fused only, is not libtorch's).
nn::ParamLayout policy_layout(const ExperimentConfig& config) {
  nn::NetShape shape = net_shape(config);
  shape.aux_head = false;
  return nn::param_layout(shape);
}

}  // namespace

std::vector<float> torch_initial_params(const ExperimentConfig& config) {
  ActorCritic model = seeded_model(config);
  return to_flat(model, policy_layout(config));
}

void export_policy(const ExperimentConfig& config, const std::vector<float>& params,
                   const std::string& path) {
  ActorCritic model(config.policy, config.env.observation.row_size());
  from_flat(params, policy_layout(config), model);
  export_torchscript(model, model_info_of(config), path);
}

}  // namespace sinav::rl
