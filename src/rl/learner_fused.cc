#include "rl/learner_fused.h"

#include <stdexcept>

#include "rl/learner_torch.h"

namespace sinav::rl {
namespace {

class FusedLearner : public Learner {
 public:
  FusedLearner(const ExperimentConfig& config, ThreadPool* pool)
      : net_(net_shape(config)), update_(net_, config.ppo, pool), pool_(pool) {
    params_ = torch_initial_params(config);
    params_.resize(net_.num_params(), 0.0f);  // the aux head's tensors (if any) start at 0
    const nn::ParamLayout& l = net_.layout();
    log_std_offset_ = l.tensors[l.log_std].offset;
    ws_.resize(pool_ != nullptr ? pool_->num_threads() : 1);
  }

  // The batch is split over the pool's threads (each env's outputs come from one slice; the
  // split depends on the thread count only, so the results do too).
  void act(const float* obs, const float* mask, int batch, float* mean, float* value) override {
    const int slices = batch >= kMinSliceBatch * static_cast<int>(ws_.size())
                           ? static_cast<int>(ws_.size())
                           : 1;
    const size_t obs_n = static_cast<size_t>(net_.shape().rows) * net_.shape().row_size;
    auto run = [&](int s) {
      const int begin = batch * s / slices, end = batch * (s + 1) / slices;
      nn::Workspace& ws = ws_[s];
      net_.forward(params_.data(), obs + begin * obs_n,
                   mask + static_cast<size_t>(begin) * net_.shape().rows, end - begin, &ws);
      std::copy_n(ws.mean.data(), static_cast<size_t>(end - begin) * nn::kActionSize,
                  mean + static_cast<size_t>(begin) * nn::kActionSize);
      std::copy_n(ws.value.data(), end - begin, value + begin);
    };
    if (slices == 1) {
      run(0);
    } else {
      pool_->parallel_for(slices, [&](int b, int e, int) {
        for (int s = b; s < e; ++s) run(s);
      });
    }
  }

  std::array<float, 2> log_std() const override {
    return {params_[log_std_offset_], params_[log_std_offset_ + 1]};
  }

  bool has_aux_head() const override { return net_.shape().aux_head; }

  UpdateStats update(const nn::RolloutView& rollout, Rng& rng) override {
    return update_.update(rollout, rng, params_.data(), &adam_);
  }

  LearnerState state() const override { return {params_, adam_}; }

  void set_state(const LearnerState& s) override {
    if (s.params.size() != net_.num_params()) {
      throw std::runtime_error("the saved network has " + std::to_string(s.params.size()) +
                               " parameters, this config's has " +
                               std::to_string(net_.num_params()));
    }
    params_ = s.params;
    adam_ = s.adam;
  }

 private:
  static constexpr int kMinSliceBatch = 8;  // smaller slices lose more than they gain

  nn::ActorCritic net_;
  nn::PpoUpdate update_;
  ThreadPool* pool_;
  std::vector<nn::Workspace> ws_;  // one per thread
  std::vector<float> params_;
  nn::AdamState adam_;
  size_t log_std_offset_ = 0;
};

}  // namespace

std::unique_ptr<Learner> make_fused_learner(const ExperimentConfig& config, ThreadPool* pool) {
  return std::make_unique<FusedLearner>(config, pool);
}

}  // namespace sinav::rl
