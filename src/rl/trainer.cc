#include "sinav/rl/trainer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "nn/gaussian.h"
#include "rl/checkpoint.h"
#include "rl/config_text.h"
#include "rl/gae.h"
#include "rl/learner.h"
#include "rl/memory_estimate.h"
#include "rl/rollout.h"
#include "sinav/base/files.h"
#include "sinav/base/rng.h"
#include "sinav/base/signals_held.h"
#include "sinav/env/vec_env.h"
#include "sinav/rl/torch_setup.h"

namespace sinav::rl {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using nn::kLogSqrt2Pi;  // nn/gaussian.h
constexpr uint64_t kActionNoiseStream = 0xAC7105;

// The lines that differ between two config texts: " saved `a`, now `b`; ...".
std::string config_difference(const std::string& saved, const std::string& now) {
  std::istringstream a(saved), b(now);
  std::string la, lb, out;
  int shown = 0;
  while (shown < 5) {
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    if (!ha && !hb) break;
    if (!ha) la.clear();
    if (!hb) lb.clear();
    if (la != lb) {
      out += " saved `" + la + "`, now `" + lb + "`;";
      ++shown;
    }
  }
  if (!out.empty()) out.pop_back();
  return out;
}

const ExperimentConfig& validated(const ExperimentConfig& c) {
  c.validate();
  check_training_memory(c);  // before anything of that size is allocated
  return c;
}

}  // namespace

struct Trainer::Impl {
  explicit Impl(const ExperimentConfig& c)
      : config(validated(c)),
        venv(c.env, c.train.num_envs, c.train.seed, c.train.threads),
        pool(c.train.threads),
        learner(make_learner(c, &pool)),
        rng(mix_seed(c.train.seed, kActionNoiseStream)) {
    configure_torch_threads(1);  // one BLAS thread: the matrices are small (docs/ppo.md)
    const int n = venv.num_envs();
    buffer.resize(c.ppo.n_steps / n, n, venv.max_humans(), venv.row_size(),
                  learner->has_aux_head());
    actions.assign(static_cast<size_t>(n) * 2, 0.0f);
    means.assign(static_cast<size_t>(n) * 2, 0.0f);
    values.assign(n, 0.0f);
    last_values.assign(n, 0.0f);
    venv.reset();
  }

  void collect_rollout();
  ProgressRow iterate();
  nn::RolloutView view() const;

  ExperimentConfig config;
  VecEnv venv;
  ThreadPool pool;  // splits each minibatch of the update (train.threads)
  std::unique_ptr<Learner> learner;
  Rng rng;
  RolloutBuffer buffer;
  std::vector<float> actions, means, values, last_values;
  int64_t steps = 0;
  int updates = 0;
  int64_t episodes = 0;
  EpisodeWindow window{100};
  IterationTiming timing;
};

nn::RolloutView Trainer::Impl::view() const {
  nn::RolloutView v;
  v.size = buffer.size();
  v.rows = buffer.rows;
  v.row_size = buffer.row_size;
  v.obs = buffer.obs.data();
  v.mask = buffer.mask.data();
  v.actions = buffer.actions.data();
  v.log_probs = buffer.log_probs.data();
  v.advantages = buffer.advantages.data();
  v.returns = buffer.returns.data();
  v.values = buffer.values.data();
  if (!buffer.targets.empty()) v.targets = buffer.targets.data();
  return v;
}

void Trainer::Impl::collect_rollout() {
  const auto t0 = Clock::now();
  const int64_t warmup = config.train.reward_warmup_steps;
  if (warmup > 0) {  // a function of the step count alone, so a resumed run rebuilds it exactly
    venv.set_training_reward(reward_warmup_weights(
        config.env.reward, config.env.reward_model, static_cast<double>(steps) / warmup));
  }
  if (config.train.world_warmup_steps > 0) venv.set_training_human_robot_space(
      world_warmup_share(config, steps));
  const int n = venv.num_envs();
  const size_t obs_n = static_cast<size_t>(n) * venv.obs_size();
  const size_t mask_n = static_cast<size_t>(n) * venv.max_humans();
  const std::array<float, 2> log_std = learner->log_std();
  const double sd[2] = {std::exp(static_cast<double>(log_std[0])),
                        std::exp(static_cast<double>(log_std[1]))};
  const double logp_const = -(log_std[0] + log_std[1]) - 2.0 * kLogSqrt2Pi;
  const double gamma = config.ppo.gamma;
  double inference = 0.0, env = 0.0;
  for (int t = 0; t < buffer.steps; ++t) {
    const size_t row = static_cast<size_t>(t) * n;
    std::memcpy(&buffer.obs[row * buffer.obs_size()], venv.observations(), sizeof(float) * obs_n);
    std::memcpy(&buffer.mask[row * buffer.rows], venv.masks(), sizeof(float) * mask_n);
    if (!buffer.targets.empty()) {  // what the aux head learns to predict from these rows
      for (int i = 0; i < n; ++i) venv.env(i).row_r_prox(&buffer.targets[(row + i) * buffer.rows]);
    }
    const auto ti = Clock::now();
    learner->act(venv.observations(), venv.masks(), n, means.data(), values.data());
    inference += seconds_since(ti);
    for (int i = 0; i < n; ++i) {
      double sq = 0.0;
      for (int k = 0; k < 2; ++k) {
        const double eps = rng.normal();
        sq += eps * eps;
        const float a = static_cast<float>(means[2 * i + k] + sd[k] * eps);
        actions[2 * i + k] = a;
        buffer.actions[(row + i) * 2 + k] = a;
      }
      buffer.log_probs[row + i] = static_cast<float>(-0.5 * sq + logp_const);
      buffer.values[row + i] = values[i];
    }
    const auto te = Clock::now();
    venv.step(actions.data());  // the env clips to [-1, 1]^2 (SPEC §3)
    env += seconds_since(te);
    for (int i = 0; i < n; ++i) {
      float reward = venv.rewards()[i];
      const bool term = venv.terminated()[i], trunc = venv.truncated()[i];
      if (trunc && !term) {
        // Bootstrap a truncated (not terminated) episode from its final observation, as SB3.
        float mean[2], value;
        learner->act(venv.final_observations() + static_cast<size_t>(i) * venv.obs_size(),
                     venv.final_masks() + static_cast<size_t>(i) * venv.max_humans(), 1, mean,
                     &value);
        reward += static_cast<float>(gamma * value);
      }
      buffer.rewards[row + i] = reward;
      buffer.dones[row + i] = term || trunc;
      if (term || trunc) {
        const EpisodeLedger& ep = venv.info(i).episode;
        window.add({ep.end, static_cast<float>(ep.ep_return), ep.steps});
        ++episodes;
      }
    }
  }
  const auto ti = Clock::now();
  learner->act(venv.observations(), venv.masks(), n, means.data(), last_values.data());
  inference += seconds_since(ti);
  compute_gae(buffer.rewards.data(), buffer.values.data(), buffer.dones.data(), last_values.data(),
              buffer.steps, n, config.ppo.gamma, config.ppo.gae_lambda, buffer.advantages.data(),
              buffer.returns.data());
  steps += buffer.size();
  timing.inference_s = inference;
  timing.env_s = env;
  timing.rollout_s = seconds_since(t0);
}

ProgressRow Trainer::Impl::iterate() {
  // Signals wait for the end of the iteration (which a stop waits for anyway) instead of
  // interrupting its products: one mask change per update (base/signals_held.h).
  const SignalsHeld held;
  collect_rollout();
  const auto t0 = Clock::now();
  const UpdateStats s = learner->update(view(), rng);
  timing.update_s = seconds_since(t0);
  ++updates;
  if (!s.finite) {
    throw TrainingDiverged("the loss or the parameters became NaN/inf in update " +
                           std::to_string(updates) + " (env step " + std::to_string(steps) + ")");
  }
  ProgressRow row;
  row.step = steps;
  row.episodes = episodes;
  window.fill(&row);
  row.update = updates;
  row.rollout_seconds = timing.rollout_s;
  row.update_seconds = timing.update_s;
  row.fps = buffer.size() / (timing.rollout_s + timing.update_s);
  row.policy_loss = s.policy_loss;
  row.value_loss = s.value_loss;
  row.entropy = s.entropy;
  row.approx_kl = s.approx_kl;
  row.clip_fraction = s.clip_fraction;
  row.explained_variance = s.explained_variance;
  row.aux_loss = s.aux_loss;
  return row;
}

Trainer::Trainer(const ExperimentConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Trainer::~Trainer() = default;
ProgressRow Trainer::iterate() { return impl_->iterate(); }
const IterationTiming& Trainer::last_timing() const { return impl_->timing; }
int64_t Trainer::steps() const { return impl_->steps; }
int Trainer::updates() const { return impl_->updates; }
const ExperimentConfig& Trainer::config() const { return impl_->config; }

void Trainer::save_checkpoint(const std::string& path) const {
  const Impl& m = *impl_;
  TrainerCheckpoint c;
  c.config = config_fingerprint(m.config);
  c.steps = m.steps;
  c.updates = m.updates;
  c.episodes = m.episodes;
  c.rng_state = m.rng.state();
  c.window.assign(m.window.episodes().begin(), m.window.episodes().end());
  c.learner = m.learner->state();
  c.env_state = m.venv.save_state();
  write_file_atomic(path, encode_checkpoint(c));
}

void Trainer::load_checkpoint(const std::string& path) {
  Impl& m = *impl_;
  std::string bytes;
  try {
    bytes = read_file(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot load checkpoint " + path + ": " + e.what());
  }
  const TrainerCheckpoint c = decode_checkpoint(bytes, path);
  const std::string now = config_fingerprint(m.config);
  if (c.config != now) {
    throw std::runtime_error(
        "cannot load checkpoint " + path +
        ": it was written with another configuration (only train.total_steps and "
        "train.checkpoint_every may change on resume; keep --threads too):" +
        config_difference(c.config, now));
  }
  try {
    m.learner->set_state(c.learner);
    m.venv.load_state(c.env_state);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot load checkpoint " + path + ": " + e.what());
  }
  m.steps = c.steps;
  m.updates = static_cast<int>(c.updates);
  m.episodes = c.episodes;
  m.rng.set_state(c.rng_state);
  m.window.clear();
  for (const EpisodeWindow::Episode& e : c.window) m.window.add(e);
}

void Trainer::export_model(const std::string& path) const {
  export_policy(impl_->config, impl_->learner->state().params, path);
}

std::vector<float> Trainer::flat_parameters() const { return impl_->learner->state().params; }

std::vector<float> Trainer::act_deterministic(const std::vector<float>& obs,
                                              const std::vector<float>& mask, int batch) const {
  std::vector<float> mean(static_cast<size_t>(batch) * 2), value(batch);
  impl_->learner->act(obs.data(), mask.data(), batch, mean.data(), value.data());
  return mean;
}

}  // namespace sinav::rl
