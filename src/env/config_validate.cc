// validate() of the config structs: every value in its range (config_ranges.h) plus the checks
// that span fields. Errors name the value by its config key path ("reward.r_si"), the same path
// the YAML file uses, so a message means the same thing whether the config came from a file or
// from code.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "config_ranges.h"
#include "sinav/experiment_config.h"

namespace sinav {
namespace {

namespace cr = config_ranges;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + " " + what);
}

void check(const char* path, double v, const cr::Real& r) {
  if (r.contains(v)) return;
  std::ostringstream s;
  s << "= " << v << " is out of range (allowed: " << r.allowed << ")";
  fail(path, s.str());
}

void check(const char* path, int64_t v, const cr::Int& r) {
  if (r.contains(v)) return;
  fail(path, "= " + std::to_string(v) + " is out of range (allowed: " + r.allowed() + ")");
}

void check_interval(const char* path, double lo, double hi, const cr::Real& r) {
  std::ostringstream value;
  value << "[" << lo << ", " << hi << "]";
  if (!r.contains(lo) || !r.contains(hi)) {
    fail(path, "= " + value.str() + " is out of range (allowed: each in " + r.allowed + ")");
  }
  if (lo > hi)
    fail(path, "= " + value.str() + " is not an interval (allowed: [min, max], min <= max)");
}

void check_layers(const char* path, const std::vector<int>& layers) {
  check(path, static_cast<int64_t>(layers.size()), cr::kNumLayers);
  for (int width : layers) {
    if (!cr::kLayerWidth.contains(width)) {
      fail(path, "has a layer of width " + std::to_string(width) + " (allowed: widths " +
                     cr::kLayerWidth.allowed() + ")");
    }
  }
}

void validate_scenario(const ScenarioSpec& spec) {
  const HumanDistribution& h = spec.humans;
  check_interval("scenario.humans_distribution.v_pref", h.v_pref_min, h.v_pref_max,
                 cr::kHumanVPref);
  check_interval("scenario.humans_distribution.cooperation", h.cooperation_min, h.cooperation_max,
                 cr::kCooperation);
  check_interval("scenario.humans_distribution.r_prox", h.r_prox_min, h.r_prox_max, cr::kRProx);
  check("scenario.humans_distribution.radius", h.radius, cr::kAgentRadius);
  check("scenario.robot.radius", spec.robot.radius, cr::kAgentRadius);
  check("scenario.robot.v_pref", spec.robot.v_pref, cr::kRobotVPref);
  if (const auto* c = std::get_if<CircleCrossing>(&spec.kind)) {
    check("scenario.humans", int64_t{c->num_humans}, cr::kHumans);
    check("scenario.circle_radius", c->radius, cr::kCircleRadius);
    check("scenario.goal_noise", c->goal_noise, cr::kGoalNoise);
    check("scenario.min_goal_distance", c->min_goal_distance, cr::kMinGoalDistance);
    if (c->goals == CircleGoals::kUniform && c->min_goal_distance > 2.0 * c->radius) {
      std::ostringstream v;
      v << "= " << c->min_goal_distance << " is longer than the circle's diameter (allowed: <= 2 "
        << "scenario.circle_radius = " << 2.0 * c->radius << " m)";
      fail("scenario.min_goal_distance", v.str());
    }
    check("scenario.min_separation", c->min_separation, cr::kMinSeparation);
  } else if (const auto* s = std::get_if<SquareCrossing>(&spec.kind)) {
    check("scenario.humans", int64_t{s->num_humans}, cr::kHumans);
    check("scenario.square_width", s->width, cr::kSquareWidth);
    check("scenario.min_separation", s->min_separation, cr::kMinSeparation);
  } else if (const auto* p = std::get_if<Passing>(&spec.kind)) {
    check("scenario.passing.r_prox", p->r_prox, cr::kRProx);
  } else if (const auto* f = std::get_if<FileScenario>(&spec.kind)) {
    if (!f->scene) fail("scenario.name", "= " + f->path + ": the scene file was not loaded");
    if (f->scene->num_humans() < 0)
      fail("scenario.name", "= " + f->path + ": the scene has no robot");
  }
  spec.sim.validate();
}

}  // namespace

double world_warmup_share(const ExperimentConfig& c, int64_t steps) {
  const double target = c.env.scenario.sim.human_robot_space;
  const int64_t start = c.train.world_warmup_start, end = c.train.world_warmup_steps;
  if (end <= 0 || steps >= end) return target;
  if (steps < start) return 1.0;
  const double t = static_cast<double>(steps - start) / static_cast<double>(end - start);
  return 1.0 + t * (target - 1.0);
}

const char* train_backend_name(TrainBackend backend) {
  return backend == TrainBackend::kFused ? "fused" : "torch";
}

void ObservationConfig::validate() const {
  check("observation.history", int64_t{history}, cr::kHistory);
  check("observation.max_humans", int64_t{max_humans}, cr::kMaxHumans);
}

void RewardWeights::validate() const {
  check("reward.R_g", goal, cr::kRewardWeight);
  check("reward.R_c", collision, cr::kRewardWeight);
  check("reward.R_time", timeout, cr::kRewardWeight);
  check("reward.R_gd1", progress_gain, cr::kRewardWeight);
  check("reward.R_gd2", progress_loss, cr::kRewardWeight);
  check("reward.R_v", velocity, cr::kRewardWeight);
  check("reward.R_prox", proxemic, cr::kRewardWeight);
  check("reward.r_si", r_si, cr::kRSi);
  check("reward.r_0prox", robot_r_prox, cr::kRobotRProx);
  check("reward.R_vpref", nav_velocity, cr::kRewardWeight);
  if (weighting != SocialWeighting::kUniform && weighting != SocialWeighting::kInverseDistance) {
    fail("reward.weighting", "is not a known weighting (allowed: uniform, inverse_distance)");
  }
}

void EnvConfig::validate() const {
  validate_scenario(scenario);
  observation.validate();
  reward.validate();
  if (reward_model != RewardModel::kSociallyIntegrated &&
      reward_model != RewardModel::kSociallyAware &&
      reward_model != RewardModel::kCollisionAvoidance) {
    fail(
        "reward.model",
        "is not a known model (allowed: socially_integrated, socially_aware, collision_avoidance)");
  }
  if (invalid_action != InvalidActionPolicy::kReject &&
      invalid_action != InvalidActionPolicy::kZero) {
    fail("env.invalid_action", "is not a known policy (allowed: reject, zero)");
  }
}

void ExperimentConfig::validate() const {
  env.validate();

  check("policy.lstm_hidden", int64_t{policy.lstm_hidden}, cr::kLayerWidth);
  check_layers("policy.policy_layers", policy.policy_layers);
  check_layers("policy.value_layers", policy.value_layers);
  if (policy.activation != "relu" && policy.activation != "tanh") {
    fail("policy.activation", "= " + policy.activation + " is not allowed (allowed: relu, tanh)");
  }
  check("policy.log_std_init", policy.log_std_init, cr::kLogStdInit);

  check("ppo.learning_rate", ppo.learning_rate, cr::kLearningRate);
  check("ppo.n_steps", int64_t{ppo.n_steps}, cr::kNSteps);
  check("ppo.batch_size", int64_t{ppo.batch_size}, cr::kBatchSize);
  check("ppo.n_epochs", int64_t{ppo.n_epochs}, cr::kNEpochs);
  check("ppo.gamma", ppo.gamma, cr::kUnit);
  check("ppo.gae_lambda", ppo.gae_lambda, cr::kUnit);
  check("ppo.clip_range", ppo.clip_range, cr::kClipRange);
  check("ppo.vf_coef", ppo.vf_coef, cr::kLossCoef);
  check("ppo.ent_coef", ppo.ent_coef, cr::kLossCoef);
  check("ppo.max_grad_norm", ppo.max_grad_norm, cr::kMaxGradNorm);

  check("train.total_steps", train.total_steps, cr::kTotalSteps);
  check("train.num_envs", int64_t{train.num_envs}, cr::kNumEnvs);
  check("train.threads", int64_t{train.threads}, cr::kThreads);
  check("train.checkpoint_every", train.checkpoint_every, cr::kCheckpointEvery);
  check("train.reward_warmup_steps", train.reward_warmup_steps, cr::kRewardWarmupSteps);
  check("train.world_warmup_steps", train.world_warmup_steps, cr::kRewardWarmupSteps);
  check("train.world_warmup_start", train.world_warmup_start, cr::kRewardWarmupSteps);
  if (train.world_warmup_start > train.world_warmup_steps) {
    fail("train.world_warmup_start", "= " + std::to_string(train.world_warmup_start) +
                                         " must be <= train.world_warmup_steps = " +
                                         std::to_string(train.world_warmup_steps));
  }

  // Across fields: a rollout is n_steps / num_envs steps of every env.
  if (ppo.n_steps % train.num_envs != 0) {
    fail("ppo.n_steps",
         "= " + std::to_string(ppo.n_steps) +
             " must be divisible by train.num_envs = " + std::to_string(train.num_envs));
  }
  if (ppo.batch_size > ppo.n_steps) {
    fail("ppo.batch_size", "= " + std::to_string(ppo.batch_size) +
                               " must be <= ppo.n_steps = " + std::to_string(ppo.n_steps));
  }
  if (train.total_steps < ppo.n_steps) {
    fail("train.total_steps", "= " + std::to_string(train.total_steps) +
                                  " must be >= ppo.n_steps = " + std::to_string(ppo.n_steps) +
                                  " (at least one update)");
  }
}

}  // namespace sinav
