// The fused back end (train.backend: fused): nn::ActorCritic and nn::PpoUpdate on a flat array.
#include "rl/learner_fused.h"

#include <algorithm>
#include <stdexcept>

#include "nn/inference_weights.h"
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
    inference_.set(net_, params_.data());
  }

  // A batch of kMinRange * threads or more is cut into one range of samples per thread, which the
  // threads take as they come free (or the calling thread alone, when that has lately been
  // faster: ShareSite). Each env's outputs come from one range; the ranges depend on the thread
  // count only, so the results do too. A smaller batch (16 envs) runs whole, from the weights as
  // nn::InferenceWeights lays them out.
  void act(const float* obs, const float* mask, int batch, float* mean, float* value) override {
    const int threads = pool_ != nullptr ? pool_->num_threads() : 1;
    const int ranges = batch >= kMinRange * threads ? threads : 1;
    if (ranges == 1) {
      inference_.forward(obs, mask, batch, &ws_, /*with_value=*/true);
    } else {
      ws_.resize(net_.shape(), batch);
      auto run = [&](int s) {
        net_.forward_rows(params_.data(), obs, mask, batch * s / ranges, batch * (s + 1) / ranges,
                          &ws_);
      };
      pool_->share(ranges, run, &act_site_);
    }
    std::copy_n(ws_.mean.data(), static_cast<size_t>(batch) * nn::kActionSize, mean);
    std::copy_n(ws_.value.data(), batch, value);
  }

  std::array<float, 2> log_std() const override {
    return {params_[log_std_offset_], params_[log_std_offset_ + 1]};
  }

  bool has_aux_head() const override { return net_.shape().aux_head; }

  UpdateStats update(const nn::RolloutView& rollout, Rng& rng) override {
    const UpdateStats stats = update_.update(rollout, rng, params_.data(), &adam_);
    inference_.set(net_, params_.data());  // the weights changed
    return stats;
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
    inference_.set(net_, params_.data());
  }

 private:
  // Rows per range at the least: a forward of 8 rows costs 0.64 of one of 16 (sinav_bench_nn), so
  // 16 envs cut in two pay only while the second thread is free, and cost 1.3x when it is not.
  static constexpr int kMinRange = 16;

  nn::ActorCritic net_;
  nn::PpoUpdate update_;
  ThreadPool* pool_;
  nn::Workspace ws_;
  ShareSite act_site_;  // act's calls (ThreadPool::share)
  std::vector<float> params_;
  nn::InferenceWeights inference_;  // of params_: the rollout's forwards, the whole batch at once
  nn::AdamState adam_;
  size_t log_std_offset_ = 0;
};

}  // namespace

std::unique_ptr<Learner> make_fused_learner(const ExperimentConfig& config, ThreadPool* pool) {
  return std::make_unique<FusedLearner>(config, pool);
}

}  // namespace sinav::rl
