// The experiment config's checks across fields and the training schedule's world warm-up.
#include "sinav/config/experiment_config.h"

#include <stdexcept>
#include <string>

#include "sinav/config/config_fields.h"

namespace sinav {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + " " + what);
}

}  // namespace

void ExperimentConfig::validate() const {
  env.validate();
  check_fields(policy, "policy");
  check_fields(ppo, "ppo");
  check_fields(train, "train");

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
  if (ppo.aux_r_prox > 0.0 && train.backend == TrainBackend::kTorch) {
    fail("ppo.aux_r_prox", "> 0 needs train.backend: fused (the torch back end has no aux head)");
  }
  if (train.world_warmup_start > train.world_warmup_steps) {
    fail("train.world_warmup_start", "= " + std::to_string(train.world_warmup_start) +
                                         " must be <= train.world_warmup_steps = " +
                                         std::to_string(train.world_warmup_steps));
  }
}

double world_warmup_share(const ExperimentConfig& c, int64_t steps) {
  const double target = c.env.scenario.sim.human_robot_space;
  const int64_t start = c.train.world_warmup_start, end = c.train.world_warmup_steps;
  if (end <= 0 || steps >= end) return target;
  if (steps < start) return 1.0;
  const double t = static_cast<double>(steps - start) / static_cast<double>(end - start);
  return 1.0 + t * (target - 1.0);
}

}  // namespace sinav
