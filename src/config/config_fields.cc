#include "sinav/config/config_fields.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <variant>

namespace sinav {
namespace {

constexpr IntRange kSteps{1, int64_t{1} << 50};
constexpr IntRange kWarmup{0, int64_t{1} << 50};
constexpr IntRange kLayerCount{1, 16};
constexpr IntRange kLayerWidth{1, 65536};

}  // namespace

const NameTable<Activation>& activation_names() {
  static const NameTable<Activation> n("activation", {"relu", "tanh"});
  return n;
}

const NameTable<TrainBackend>& train_backend_names() {
  static const NameTable<TrainBackend> n("train back end", {"fused", "torch"});
  return n;
}

void for_each_field(PolicyConfig& p, FieldVisitor& v) {
  int_field(v, {"lstm_hidden", "", "LSTM hidden size over the human rows"}, p.lstm_hidden,
            kLayerWidth);
  v.widths({"policy_layers", "", "actor MLP"}, p.policy_layers, kLayerCount, kLayerWidth);
  v.widths({"value_layers", "", "critic MLP"}, p.value_layers, kLayerCount, kLayerWidth);
  enum_field(v, {"activation", "", "MLP activation"}, p.activation, activation_names());
  v.real({"log_std_init", "",
          "initial log standard deviation of the Gaussian (SB3's default is 0; with 0 no policy "
          "learned circle crossing here, see docs/results.md)"},
         p.log_std_init, {-20.0, 2.0, "[-20, 2]"});
}

void for_each_field(PpoConfig& p, FieldVisitor& v) {
  v.real({"learning_rate", "", "Adam"}, p.learning_rate, {kPositive, 1.0, "(0, 1]"});
  int_field(v, {"n_steps", "env steps",
                "steps per update over all envs (divisible by `train.num_envs`)"},
            p.n_steps, {1, int64_t{1} << 30});
  int_field(v, {"batch_size", "samples", "minibatch size (<= `n_steps`)"}, p.batch_size,
            {1, int64_t{1} << 30});
  int_field(v, {"n_epochs", "", "passes over each rollout"}, p.n_epochs, {1, 1000});
  v.real({"gamma", "", "discount"}, p.gamma, {0.0, 1.0, "[0, 1]"});
  v.real({"gae_lambda", "", "GAE lambda"}, p.gae_lambda, {0.0, 1.0, "[0, 1]"});
  v.real({"clip_range", "", "PPO ratio clip"}, p.clip_range, {kPositive, 10.0, "(0, 10]"});
  v.real({"vf_coef", "", "value loss coefficient"}, p.vf_coef, {0.0, 1000.0, "[0, 1000]"});
  v.real({"ent_coef", "", "entropy coefficient"}, p.ent_coef, {0.0, 1000.0, "[0, 1000]"});
  v.real({"max_grad_norm", "", "gradient norm clip"}, p.max_grad_norm,
         {kPositive, kInf, "> 0"});
  v.boolean({"normalize_advantage", "", "normalise advantages per minibatch"},
            p.normalize_advantage);
  v.real({"aux_r_prox", "",
          "beyond the paper: > 0 adds an auxiliary head that predicts each human's hidden r_prox "
          "from the shared LSTM's state after its row, its mean squared error weighted by this "
          "beside PPO's loss (the fused back end; the head is not exported). docs/adaptation.md"},
         p.aux_r_prox, {0.0, 1000.0, "[0, 1000]"});
}

void for_each_field(TrainConfig& t, FieldVisitor& v) {
  v.integer({"total_steps", "env steps", "length of the run (>= `ppo.n_steps`)"}, t.total_steps,
            kSteps);
  int_field(v, {"num_envs", "", "parallel environments"}, t.num_envs, {1, 4096});
  int_field(v, {"threads", "",
                "threads that split each PPO minibatch and the rollout's inference (docs/ppo.md)"},
            t.threads, {1, 1024});
  v.seed({"seed", "", "the run's seed"}, t.seed);
  v.integer({"checkpoint_every", "env steps", "steps between checkpoints"}, t.checkpoint_every,
            kSteps);
  v.integer({"reward_warmup_steps", "env steps",
             "reward warm-up: over these first steps the robot's training reward moves linearly "
             "from the collision-avoidance shaping to the configured reward — `R_prox` fades in "
             "from 0 and, for `socially_integrated`, the preferred-speed term fades out from "
             "`R_v` to `R_vpref`; from then on the configured reward. 0: no warm-up (Table I). "
             "Metrics always use the configured reward. docs/calibration.md"},
            t.reward_warmup_steps, kWarmup);
  v.integer({"world_warmup_steps", "env steps",
             "world warm-up (a curriculum over the world, not the reward): episodes that start "
             "before `world_warmup_start` have humans keep their whole personal space from the "
             "robot; from there the share falls linearly to `sim.human_robot_space`, reached at "
             "this step. 0: the configured world from the first step. docs/calibration.md"},
            t.world_warmup_steps, kWarmup);
  v.integer({"world_warmup_start", "env steps",
             "where the world warm-up's fall begins (<= `world_warmup_steps`)"},
            t.world_warmup_start, kWarmup);
  enum_field(v,
             {"backend", "",
              "how the network and the PPO update are computed: hand-written forward and "
              "backward passes on OpenBLAS (`fused`, src/nn) or libtorch autograd (`torch`, the "
              "reference; the same results up to float rounding, slower). docs/ppo.md"},
             t.backend, train_backend_names());
  v.real({"converge_success_rate", "",
          "early stop: the run ends (model written) once the training success rate (last 100 "
          "episodes) has been >= this for `converge_updates` updates in a row; 0: run to "
          "`total_steps`. docs/sweeps.md"},
         t.converge_success_rate, {0.0, 1.0, "[0, 1]"});
  int_field(v, {"converge_updates", "updates", "see `converge_success_rate`"}, t.converge_updates,
            {1, 1000000});
}

void for_each_field(ExperimentConfig& c, FieldVisitor& v) {
  v.begin_section("sim");
  for_each_field(c.env.scenario.sim, v);
  v.end_section();
  v.begin_section("observation");
  for_each_field(c.env.observation, v);
  v.end_section();
  v.begin_section("reward");
  for_each_reward_field(c.env.reward_model, c.env.reward, v);
  v.end_section();
  v.begin_section("env");
  for_each_env_field(c.env, v);
  v.end_section();
  v.begin_section("policy");
  for_each_field(c.policy, v);
  v.end_section();
  v.begin_section("ppo");
  for_each_field(c.ppo, v);
  v.end_section();
  v.begin_section("train");
  for_each_field(c.train, v);
  v.end_section();
}

}  // namespace sinav
