// PPO's update (SB3's formulas, docs/ppo.md) on the fused actor-critic: per minibatch the clipped
// surrogate, the value loss and the entropy term with their gradients written by hand, the
// global gradient-norm clip and Adam as libtorch computes them. Torch-free.
//
// With a ThreadPool of T threads every minibatch runs in three rounds of items that the threads
// take as they come free (ThreadPool::share): the forward and the layers' deltas on T ranges of
// samples, the weight gradients on the network's pieces (ActorCritic::weight_gradient), and Adam
// on fixed slices of the parameters. The items depend on T only and every sum runs in sample (or
// slice) order, so a run is bit-for-bit the same for a given thread count however the items fell
// to the threads, and a thread kept off its core by another job delays no one but itself.
// A minibatch runs on the calling thread alone while that has lately been faster (ShareSite: a
// busy machine), its first round then as one range of samples where that is exact: where the
// kernels give one range the bits of T (checked once per minibatch length, by computing it both
// ways). Then one and T threads give the same bits, too.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "nn/actor_critic.h"
#include "sinav/base/rng.h"
#include "sinav/base/thread_pool.h"
#include "sinav/config/learning.h"

namespace sinav::nn {

struct UpdateStats {
  double policy_loss = 0.0;         // mean over minibatches of the clipped surrogate loss
  double value_loss = 0.0;          // mean squared error of the value head
  double entropy = 0.0;             // mean policy entropy (nats)
  double approx_kl = 0.0;           // mean of (ratio - 1) - log ratio
  double clip_fraction = 0.0;       // fraction of samples with |ratio - 1| > clip
  double explained_variance = 0.0;  // of the rollout's values for its returns
  double grad_norm = 0.0;           // mean pre-clip gradient norm
  double aux_loss = 0.0;            // mean squared error of the aux head (ppo.aux_r_prox)
  bool finite = true;               // false if a loss or gradient was NaN/inf
};

// One rollout as PPO reads it (rows of n samples, row-major).
struct RolloutView {
  int size = 0;                      // n
  int rows = 0, row_size = 0;
  const float* obs = nullptr;        // (n, rows, row_size)
  const float* mask = nullptr;       // (n, rows)
  const float* actions = nullptr;    // (n, 2), unclipped samples
  const float* log_probs = nullptr;  // (n)
  const float* advantages = nullptr; // (n)
  const float* returns = nullptr;    // (n)
  const float* values = nullptr;     // (n), for the explained variance
  const float* targets = nullptr;    // (n, rows): each row's hidden r_prox, for the aux head
};

// 1 - Var(returns - values) / Var(returns); NaN when Var(returns) = 0 (as SB3).
double explained_variance(const float* values, const float* returns, int n);

// Adam as torch::optim::Adam (betas 0.9, 0.999, no weight decay): its moments and step count.
struct AdamState {
  std::vector<float> exp_avg, exp_avg_sq;  // (num_params)
  int64_t step = 0;
};

// One optimizer step after libtorch's clip_grad_norm_ (the gradient scaled by
// max_grad_norm / (norm + 1e-6) when that is < 1), then Adam with eps. Returns the gradient norm
// before clipping. The elements are cut into fixed slices shared over `pool` (null: the calling
// thread); the norm's partial sums are added in slice order, so the result is the same on any
// thread count.
double clip_and_adam_step(const PpoConfig& config, double eps, const float* grad, float* params,
                          AdamState* state, ThreadPool* pool);

class PpoUpdate {
 public:
  // pool: null or a pool whose threads share every minibatch (deterministic per thread count).
  PpoUpdate(const ActorCritic& net, const PpoConfig& config, ThreadPool* pool);
  ~PpoUpdate();

  // Called with the summed gradient of each minibatch before clipping (an all-reduce goes here).
  using GradientHook = std::function<void(float* grad, size_t n)>;
  void set_gradient_hook(GradientHook hook) { hook_ = std::move(hook); }

  // n_epochs passes over the rollout in minibatches drawn with `rng` (the same Fisher-Yates draws
  // as the torch back end), one Adam step each.
  UpdateStats update(const RolloutView& rollout, Rng& rng, float* params, AdamState* adam);

  // The minibatch gradient of the loss at `params` (exposed for the tests against libtorch):
  // rows `index` of the rollout, advantages normalised over them when the config says so.
  // Returns the minibatch statistics (policy_loss, value_loss, entropy, approx_kl, clip_fraction).
  UpdateStats minibatch_gradient(const RolloutView& rollout, const int64_t* index, int len,
                                 const float* params, float* grad);

 private:
  // One sample's share of the minibatch's losses and of log_std's gradient, summed in sample
  // order after the first round (so that how the samples were split does not change the sums).
  struct SampleTerms {
    double policy_loss = 0, value_loss = 0, approx_kl = 0, clip_fraction = 0;
    double d_log_std[kActionSize] = {};
  };
  // Forward, losses and deltas of samples [begin, end) of the minibatch of `len`.
  void run_range(const RolloutView& r, const int64_t* index, int begin, int end, int len,
                 const float* params);
  // The aux head's squared errors and its gradient dL/daux (rows, len) on samples [begin, end).
  void aux_loss_gradient(const RolloutView& r, const int64_t* index, int begin, int end, int len);
  // How a minibatch's rounds run: shared over the pool, or on the calling thread as the pool's
  // items or (exact only) with the first round as one range.
  enum class Way { kShared, kItems, kOneRange };
  // The first two rounds: the deltas on `ranges` ranges of samples, then the weight gradients.
  void gradients(const RolloutView& r, const int64_t* index, int len, const float* params,
                 float* grad, int ranges, Way way);
  // log_std's gradient and the statistics, from the samples' terms in order.
  UpdateStats sums(const float* params, float* grad, int len) const;
  // Whether one range of `len` samples gives the bits of `ranges` ranges on these kernels
  // (oneDNN's AVX-512 sgemm does on the paper's shapes, its AVX2 one does not): computed both
  // ways the first time a length comes.
  bool one_range_is_exact(const RolloutView& r, const int64_t* index, int len, const float* params,
                          int ranges);

  const ActorCritic& net_;
  PpoConfig config_;
  ThreadPool* pool_;
  int threads_ = 1;
  std::vector<SampleTerms> terms_;  // per sample of the minibatch
  std::vector<double> aux_terms_;   // (len, rows): the aux head's squared errors, scaled
  std::vector<std::pair<int, bool>> one_range_exact_;  // per minibatch length seen
  ShareSite site_;                                     // whether the minibatches run shared or solo
  bool last_solo_ = false;  // how the last minibatch ran: its Adam step runs the same way
  Workspace ws_;                                              // the whole minibatch's
  std::vector<float> obs_, mask_, d_mean_, d_value_, d_aux_;  // the minibatch's, gathered
  std::vector<float> normalized_adv_;
  int64_t aux_real_rows_ = 0;  // real rows of the minibatch: the aux loss's mean is over them
  std::vector<float> grad_;
  GradientHook hook_;
};

}  // namespace sinav::nn
