// The learning settings of an experiment: the policy network, PPO and the training run (SPEC
// §7, Table I). Their field tables are in config/config_fields.h; the torch-free learner
// (src/nn) reads them without the environment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/name_table.h"

namespace sinav {

enum class Activation { kRelu, kTanh };
const NameTable<Activation>& activation_names();  // relu, tanh

struct PolicyConfig {
  int lstm_hidden = 64;                     // LSTM hidden size over the human rows
  std::vector<int> policy_layers{256, 256}; // actor MLP
  std::vector<int> value_layers{256, 256};  // critic MLP
  Activation activation = Activation::kRelu;  // of the MLPs' hidden layers
  double log_std_init = -1.0;  // initial log std of the Gaussian (SB3: 0; see docs/ppo.md)
};

struct PpoConfig {
  double learning_rate = 3e-4;      // Adam
  int n_steps = 2048;               // env steps per update, over all parallel envs
  int batch_size = 64;              // minibatch size
  int n_epochs = 2;
  double gamma = 0.99;
  double gae_lambda = 0.95;
  double clip_range = 0.2;
  double vf_coef = 0.5;
  double ent_coef = 0.0;
  double max_grad_norm = 0.5;
  bool normalize_advantage = true;  // per minibatch
  // Beyond the paper (docs/adaptation.md): > 0 adds the auxiliary head that predicts each row's
  // hidden r_prox from the shared LSTM, its mean squared error weighted by this beside PPO's loss.
  double aux_r_prox = 0.0;
};

// How the network and its PPO update are computed (docs/ppo.md).
enum class TrainBackend {
  kFused,  // hand-written forward/backward on OpenBLAS (src/nn)
  kTorch,  // libtorch autograd, the reference
};
const NameTable<TrainBackend>& train_backend_names();  // fused, torch
inline const char* train_backend_name(TrainBackend backend) {
  return train_backend_names().c_str(backend);
}

struct TrainConfig {
  int64_t total_steps = 2'000'000;  // env steps
  int num_envs = 16;                // parallel envs (n_steps must be divisible by it)
  int threads = 2;                  // env stepping threads
  uint64_t seed = 0;
  int64_t checkpoint_every = 100'000;  // env steps between checkpoints
  // Env steps over which the training reward moves from the collision-avoidance shaping to the
  // configured reward (reward_warmup_weights); 0: the configured reward from the first step.
  int64_t reward_warmup_steps = 0;
  // The world warm-up (world_warmup_share): the episodes that start before env step
  // world_warmup_start have humans keep their whole personal space from the robot; from there
  // the share falls linearly to sim.human_robot_space, reached at world_warmup_steps. 0: the
  // configured world from the first step. The reward is untouched.
  int64_t world_warmup_steps = 0;
  int64_t world_warmup_start = 0;  // <= world_warmup_steps
  TrainBackend backend = TrainBackend::kFused;
  // Early stop at convergence: once the success rate over the last 100 training episodes has been
  // >= converge_success_rate for converge_updates updates in a row. 0: off (run total_steps).
  double converge_success_rate = 0.0;
  int converge_updates = 20;
};

}  // namespace sinav
