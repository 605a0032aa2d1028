#include "rl/trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rl/config_text.h"
#include "rl/files.h"
#include "rl/gae.h"
#include "rl/policy.h"
#include "rl/ppo.h"
#include "rl/rollout.h"
#include "rl/torch_setup.h"
#include "sinav/rng.h"
#include "sinav/vec_env.h"

namespace sinav::rl {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr double kLogSqrt2Pi = 0.91893853320467274178;
constexpr const char* kCheckpointFormat = "sinav-checkpoint-1";
constexpr uint64_t kActionNoiseStream = 0xAC7105;

void validate_for_training(const ExperimentConfig& c) {
  const PpoConfig& p = c.ppo;
  const TrainConfig& t = c.train;
  auto bad = [](const std::string& s) { throw std::invalid_argument(s); };
  if (t.num_envs < 1) bad("train.num_envs must be >= 1");
  if (t.threads < 1) bad("train.threads must be >= 1");
  if (t.total_steps < 0) bad("train.total_steps must be >= 0");
  if (t.checkpoint_every < 1) bad("train.checkpoint_every must be >= 1");
  if (p.n_steps < 1 || p.n_steps % t.num_envs != 0) {
    bad("ppo.n_steps (" + std::to_string(p.n_steps) + ") must be a positive multiple of " +
        "train.num_envs (" + std::to_string(t.num_envs) + ")");
  }
  if (p.batch_size < 1) bad("ppo.batch_size must be >= 1");
  if (p.n_epochs < 1) bad("ppo.n_epochs must be >= 1");
  if (!(p.learning_rate > 0)) bad("ppo.learning_rate must be > 0");
  if (!(p.gamma >= 0 && p.gamma <= 1)) bad("ppo.gamma must be in [0, 1]");
  if (!(p.gae_lambda >= 0 && p.gae_lambda <= 1)) bad("ppo.gae_lambda must be in [0, 1]");
  if (!(p.clip_range > 0)) bad("ppo.clip_range must be > 0");
  if (!(p.max_grad_norm > 0)) bad("ppo.max_grad_norm must be > 0");
  c.env.validate();
}

PolicyLayout layout_of(const ExperimentConfig& c) {
  PolicyLayout l;
  l.history = c.env.observation.history;
  l.max_humans = c.env.observation.max_humans;
  l.row_size = c.env.observation.row_size();
  l.ego_frame = c.env.observation.ego_frame;
  l.kinematics = c.env.scenario.sim.kinematics == Kinematics::kHolonomic ? "holonomic" : "unicycle";
  l.reward_model = reward_model_name(c.env.reward_model);
  return l;
}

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

bool all_ones(const float* m, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (m[i] < 0.5f) return false;
  }
  return true;
}

}  // namespace

struct Trainer::Impl {
  explicit Impl(const ExperimentConfig& c)
      : config(c),
        venv((validate_for_training(c), c.env), c.train.num_envs, c.train.seed, c.train.threads),
        model((torch::manual_seed(c.train.seed), ActorCritic(c.policy, venv.row_size()))),
        ppo(model, c.ppo, c.train.threads),
        rng(mix_seed(c.train.seed, kActionNoiseStream)) {
    configure_torch_threads(1);
    const int n = venv.num_envs();
    buffer.resize(c.ppo.n_steps / n, n, venv.max_humans(), venv.row_size());
    actions.assign(static_cast<size_t>(n) * 2, 0.0f);
    last_values.assign(n, 0.0f);
    obs_t = torch::from_blob(venv.observations(), {n, venv.max_humans(), venv.row_size()});
    mask_t = torch::from_blob(venv.masks(), {n, venv.max_humans()});
    venv.reset();
  }

  PolicyOutput infer(const torch::Tensor& obs, const torch::Tensor& mask, bool real) {
    c10::InferenceMode guard;
    return model->forward(obs, mask, real);
  }

  void collect_rollout();
  ProgressRow iterate();

  ExperimentConfig config;
  VecEnv venv;
  ActorCritic model;
  Ppo ppo;
  Rng rng;
  RolloutBuffer buffer;
  std::vector<float> actions, last_values;
  torch::Tensor obs_t, mask_t;
  int64_t steps = 0;
  int updates = 0;
  int64_t episodes = 0;
  EpisodeWindow window{100};
  IterationTiming timing;
};

void Trainer::Impl::collect_rollout() {
  const auto t0 = Clock::now();
  const int64_t warmup = config.train.reward_warmup_steps;
  if (warmup > 0) {  // a function of the step count alone, so a resumed run rebuilds it exactly
    venv.set_training_reward(reward_warmup_weights(
        config.env.reward, config.env.reward_model, static_cast<double>(steps) / warmup));
  }
  const int n = venv.num_envs();
  const size_t obs_n = static_cast<size_t>(n) * venv.obs_size();
  const size_t mask_n = static_cast<size_t>(n) * venv.max_humans();
  model->eval();
  const float log_std[2] = {model->log_std()[0].item<float>(), model->log_std()[1].item<float>()};
  const double sd[2] = {std::exp(static_cast<double>(log_std[0])),
                        std::exp(static_cast<double>(log_std[1]))};
  const double logp_const = -(log_std[0] + log_std[1]) - 2.0 * kLogSqrt2Pi;
  const double gamma = config.ppo.gamma;
  double inference = 0.0, env = 0.0;
  for (int t = 0; t < buffer.steps; ++t) {
    const size_t row = static_cast<size_t>(t) * n;
    std::memcpy(&buffer.obs[row * buffer.obs_size()], venv.observations(), sizeof(float) * obs_n);
    std::memcpy(&buffer.mask[row * buffer.rows], venv.masks(), sizeof(float) * mask_n);
    const auto ti = Clock::now();
    const PolicyOutput out = infer(obs_t, mask_t, all_ones(venv.masks(), mask_n));
    inference += seconds_since(ti);
    const float* mean = out.mean.data_ptr<float>();
    const float* value = out.value.data_ptr<float>();
    for (int i = 0; i < n; ++i) {
      double sq = 0.0;
      for (int k = 0; k < 2; ++k) {
        const double eps = rng.normal();
        sq += eps * eps;
        const float a = static_cast<float>(mean[2 * i + k] + sd[k] * eps);
        actions[2 * i + k] = a;
        buffer.actions[(row + i) * 2 + k] = a;
      }
      buffer.log_probs[row + i] = static_cast<float>(-0.5 * sq + logp_const);
      buffer.values[row + i] = value[i];
    }
    const auto te = Clock::now();
    venv.step(actions.data());  // the env clips to [-1, 1]^2 (SPEC §3)
    env += seconds_since(te);
    for (int i = 0; i < n; ++i) {
      float reward = venv.rewards()[i];
      const bool term = venv.terminated()[i], trunc = venv.truncated()[i];
      if (trunc && !term) {
        // Bootstrap a truncated (not terminated) episode from its final observation, as SB3.
        const int64_t r = venv.max_humans(), rs = venv.row_size();
        const torch::Tensor fo =
            torch::from_blob(venv.final_observations() + i * r * rs, {1, r, rs});
        const torch::Tensor fm = torch::from_blob(venv.final_masks() + i * r, {1, r});
        reward += static_cast<float>(gamma * infer(fo, fm, false).value.item<float>());
      }
      buffer.rewards[row + i] = reward;
      buffer.dones[row + i] = term || trunc;
      if (term || trunc) {
        const EpisodeSummary& ep = venv.info(i).episode;
        window.add({ep.end, static_cast<float>(ep.ep_return), ep.steps});
        ++episodes;
      }
    }
  }
  const auto ti = Clock::now();
  const PolicyOutput out = infer(obs_t, mask_t, all_ones(venv.masks(), mask_n));
  inference += seconds_since(ti);
  std::memcpy(last_values.data(), out.value.data_ptr<float>(), sizeof(float) * n);
  compute_gae(buffer.rewards.data(), buffer.values.data(), buffer.dones.data(), last_values.data(),
              buffer.steps, n, config.ppo.gamma, config.ppo.gae_lambda, buffer.advantages.data(),
              buffer.returns.data());
  steps += buffer.size();
  timing.inference_s = inference;
  timing.env_s = env;
  timing.rollout_s = seconds_since(t0);
}

ProgressRow Trainer::Impl::iterate() {
  collect_rollout();
  const auto t0 = Clock::now();
  const UpdateStats s = ppo.update(buffer, rng);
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
  torch::serialize::OutputArchive ar;
  ar.write("format", c10::IValue(std::string(kCheckpointFormat)));
  ar.write("config", c10::IValue(config_fingerprint(m.config)));
  torch::serialize::OutputArchive model_ar, optim_ar;
  m.model->save(model_ar);
  const_cast<Ppo&>(m.ppo).optimizer().save(optim_ar);
  ar.write("model", model_ar);
  ar.write("optimizer", optim_ar);
  uint64_t rng_state = m.rng.state();
  int64_t rng_bits;
  std::memcpy(&rng_bits, &rng_state, sizeof(rng_bits));
  ar.write("counters", torch::tensor(std::vector<int64_t>{m.steps, m.updates, m.episodes, rng_bits},
                                     torch::kLong));
  const auto& eps = m.window.episodes();
  torch::Tensor window = torch::zeros({static_cast<int64_t>(eps.size()), 3}, torch::kDouble);
  for (size_t i = 0; i < eps.size(); ++i) {
    window[i][0] = static_cast<double>(static_cast<int>(eps[i].end));
    window[i][1] = static_cast<double>(eps[i].ep_return);
    window[i][2] = static_cast<double>(eps[i].length);
  }
  ar.write("window", window);
  const std::string env = m.venv.save_state();
  ar.write("env", torch::from_blob(const_cast<char*>(env.data()),
                                   {static_cast<int64_t>(env.size())}, torch::kUInt8)
                      .clone());
  std::ostringstream os;
  ar.save_to(os);
  write_file_atomic(path, os.str());
}

void Trainer::load_checkpoint(const std::string& path) {
  Impl& m = *impl_;
  if (!fs::exists(path)) throw std::runtime_error("checkpoint " + path + " does not exist");
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    c10::IValue format, config;
    if (!ar.try_read("format", format) || !format.isString() ||
        format.toStringRef() != kCheckpointFormat) {
      throw std::runtime_error("not a sinav checkpoint (format " + std::string(kCheckpointFormat) +
                               ")");
    }
    ar.read("config", config);
    if (config.toStringRef() != config_fingerprint(m.config)) {
      throw std::runtime_error(
          "it was written with another configuration (only train.total_steps and "
          "train.checkpoint_every may change on resume; keep --threads too):" +
          config_difference(config.toStringRef(), config_fingerprint(m.config)));
    }
    torch::serialize::InputArchive model_ar, optim_ar;
    ar.read("model", model_ar);
    ar.read("optimizer", optim_ar);
    m.model->load(model_ar);
    m.ppo.optimizer().load(optim_ar);
    torch::Tensor counters, window, env;
    ar.read("counters", counters);
    ar.read("window", window);
    ar.read("env", env);
    if (counters.numel() != 4) throw std::runtime_error("bad counters");
    m.steps = counters[0].item<int64_t>();
    m.updates = static_cast<int>(counters[1].item<int64_t>());
    m.episodes = counters[2].item<int64_t>();
    const int64_t rng_bits = counters[3].item<int64_t>();
    uint64_t rng_state;
    std::memcpy(&rng_state, &rng_bits, sizeof(rng_state));
    m.rng.set_state(rng_state);
    m.window.clear();
    for (int64_t i = 0; i < window.size(0); ++i) {
      m.window.add({static_cast<EpisodeEnd>(static_cast<int>(window[i][0].item<double>())),
                    static_cast<float>(window[i][1].item<double>()),
                    static_cast<int>(window[i][2].item<double>())});
    }
    env = env.contiguous();
    m.venv.load_state(std::string(reinterpret_cast<const char*>(env.data_ptr<uint8_t>()),
                                  static_cast<size_t>(env.numel())));
  } catch (const std::exception& e) {
    std::string what = e.what();
    const size_t nl = what.find("\nException raised from");  // trim c10's stack traces
    if (nl != std::string::npos) what.resize(nl);
    throw std::runtime_error("cannot load checkpoint " + path + ": " + what);
  }
}

void Trainer::export_model(const std::string& path) const {
  torch::jit::Module script = make_torchscript(impl_->model, layout_of(impl_->config));
  std::ostringstream os;
  script.save(os);
  write_file_atomic(path, os.str());
}

std::vector<float> Trainer::flat_parameters() const {
  std::vector<float> out;
  for (const auto& p : impl_->model->parameters()) {
    const torch::Tensor c = p.detach().contiguous().view(-1);
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

std::vector<float> Trainer::act_deterministic(const std::vector<float>& obs,
                                              const std::vector<float>& mask, int batch) const {
  const int64_t r = impl_->venv.max_humans(), rs = impl_->venv.row_size();
  const torch::Tensor o = torch::from_blob(const_cast<float*>(obs.data()), {batch, r, rs});
  const torch::Tensor m = torch::from_blob(const_cast<float*>(mask.data()), {batch, r});
  const PolicyOutput out = impl_->infer(o, m, all_ones(mask.data(), mask.size()));
  return std::vector<float>(out.mean.data_ptr<float>(), out.mean.data_ptr<float>() + 2 * batch);
}

// ---------------------------------------------------------------------------------------------
// The run directory

std::string latest_checkpoint(const std::string& dir) {
  std::string best;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return best;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ckpt_", 0) == 0 && name.size() > 3 &&
        name.compare(name.size() - 3, 3, ".pt") == 0 && name > fs::path(best).filename().string()) {
      best = e.path().string();
    }
  }
  return best;
}

namespace {

std::string checkpoint_name(const std::string& dir, int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "ckpt_%012lld.pt", static_cast<long long>(step));
  return (fs::path(dir) / buf).string();
}

// Keeps the newest two checkpoints.
void prune_checkpoints(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("ckpt_", 0) == 0) names.push_back(e.path().string());
  }
  std::sort(names.begin(), names.end());
  for (size_t i = 0; i + 2 < names.size(); ++i) fs::remove(names[i]);
}

}  // namespace

TrainOutcome run_training(const ExperimentConfig& config, const TrainOptions& opt) {
  std::ostream& log = opt.log ? *opt.log : std::cerr;
  const fs::path out(opt.out_dir);
  const fs::path ckdir = out / "checkpoints";
  const fs::path csv = out / "progress.csv";
  const bool has_run = fs::exists(csv) || fs::exists(ckdir) || fs::exists(out / "model.pt");
  if (has_run && !opt.resume && !opt.force) {
    throw std::runtime_error(opt.out_dir +
                             " holds another run (progress.csv, checkpoints/ or model.pt); use "
                             "--resume to continue it or --force to overwrite it");
  }
  if (opt.force && !opt.resume) {
    for (const char* f : {"progress.csv", "model.pt", "summary.json", "config.yaml"}) {
      fs::remove(out / f);
    }
    fs::remove_all(ckdir);
  }
  fs::create_directories(ckdir);

  configure_torch_threads(1);
  const BlasInfo blas = detect_blas();
  log << "sinav train: " << blas.describe() << "\n";
  if (blas.reference) {
    log << "WARNING: libtorch is using the REFERENCE BLAS, about 7x slower than OpenBLAS.\n"
        << "WARNING: install libopenblas0-pthread (update-alternatives --config "
           "libblas.so.3-x86_64-linux-gnu) for full speed.\n";
  }

  Trainer trainer(config);
  std::string last_ckpt;
  if (opt.resume) {
    last_ckpt = latest_checkpoint(ckdir.string());
    if (last_ckpt.empty()) {
      throw std::runtime_error("--resume: no checkpoint in " + ckdir.string());
    }
    trainer.load_checkpoint(last_ckpt);
    truncate_progress_csv(csv.string(), trainer.steps());
    log << "sinav train: resumed from " << last_ckpt << " at step " << trainer.steps() << "\n";
  } else {
    write_file_atomic(csv.string(), std::string(kProgressColumns) + "\n");
  }
  write_file_atomic((out / "config.yaml").string(), config_to_yaml(config));

  const int64_t total = config.train.total_steps;
  const int64_t start_step = trainer.steps();
  int64_t last_ckpt_step = trainer.steps();
  const auto t0 = Clock::now();
  auto last_log = t0;
  TrainOutcome outcome;
  int local_updates = 0;
  while (trainer.steps() < total) {
    ProgressRow row;
    try {
      row = trainer.iterate();
    } catch (const TrainingDiverged& e) {
      throw TrainingDiverged(std::string(e.what()) + "; stopped. The last good checkpoint is " +
                             (last_ckpt.empty() ? std::string("(none)") : last_ckpt));
    }
    outcome.last = row;
    ++local_updates;
    append_line(csv.string(), format_progress_row(row));
    const double elapsed = seconds_since(t0);
    if (opt.progress_bar) {
      log << "\r" << progress_bar_line(row, total, elapsed, start_step) << "\x1b[K" << std::flush;
    } else if (seconds_since(last_log) >= 10.0 || trainer.steps() >= total) {
      last_log = Clock::now();
      char buf[256];
      std::snprintf(buf, sizeof(buf),
                    "step %lld/%lld  %.0f steps/s  episodes %lld  success %.2f  collision %.2f  "
                    "timeout %.2f  return %.2f",
                    static_cast<long long>(row.step), static_cast<long long>(total),
                    (row.step - start_step) / std::max(elapsed, 1e-9),
                    static_cast<long long>(row.episodes), row.success_rate, row.collision_rate,
                    row.timeout_rate, row.ep_return_mean);
      log << buf << "\n" << std::flush;
    }
    if (opt.stop_after_updates >= 0 && local_updates >= opt.stop_after_updates) {
      outcome.killed = true;
      break;
    }
    const bool stop = opt.stop && opt.stop->load();
    if (stop || trainer.steps() - last_ckpt_step >= config.train.checkpoint_every ||
        trainer.steps() >= total) {
      last_ckpt = checkpoint_name(ckdir.string(), trainer.steps());
      trainer.save_checkpoint(last_ckpt);
      prune_checkpoints(ckdir.string());
      last_ckpt_step = trainer.steps();
    }
    if (stop) {
      outcome.interrupted = true;
      break;
    }
  }
  if (opt.progress_bar) log << "\n";
  outcome.steps = trainer.steps();
  outcome.updates = trainer.updates();
  outcome.wall_seconds = seconds_since(t0);
  if (outcome.killed || outcome.interrupted) return outcome;

  if (last_ckpt_step != trainer.steps()) {  // e.g. total_steps already reached on resume
    last_ckpt = checkpoint_name(ckdir.string(), trainer.steps());
    trainer.save_checkpoint(last_ckpt);
    prune_checkpoints(ckdir.string());
  }
  outcome.model_path = (out / "model.pt").string();
  trainer.export_model(outcome.model_path);
  const ProgressRow& r = outcome.last;
  nlohmann::json j = {
      {"steps", outcome.steps},
      {"updates", outcome.updates},
      {"episodes", r.episodes},
      {"wall_seconds_this_process", outcome.wall_seconds},
      {"steps_per_second", (outcome.steps - start_step) / std::max(outcome.wall_seconds, 1e-9)},
      {"success_rate", r.success_rate},
      {"collision_rate", r.collision_rate},
      {"timeout_rate", r.timeout_rate},
      {"ep_return_mean", r.ep_return_mean},
      {"ep_length_mean", r.ep_length_mean},
      {"window_episodes", 100},
      {"seed", config.train.seed},
      {"num_envs", config.train.num_envs},
      {"threads", config.train.threads},
      {"blas", blas.library},
      {"model", "model.pt"},
      {"checkpoint", fs::path(last_ckpt).filename().string()}};
  write_file_atomic((out / "summary.json").string(), j.dump(2) + "\n");
  return outcome;
}

}  // namespace sinav::rl
