#include "rl/memory_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace sinav::rl {
namespace {

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e18;
}

}  // namespace

MemoryEstimate training_memory(const ExperimentConfig& c) {
  constexpr double kFloat = 4.0;
  const double rows = c.env.observation.max_humans;
  const double row = c.env.observation.row_size();
  const double envs = c.train.num_envs;
  MemoryEstimate m;
  // The rollout keeps every step's observation and mask; the vector env four observation
  // buffers (live, final, and the two the learner reads) and each env its history.
  m.rollout_bytes = kFloat * (static_cast<double>(c.ppo.n_steps) * rows * (row + 1.0) +
                              4.0 * envs * rows * row);
  // The LSTM (4 gates over input and hidden) and both MLPs, each weight four times (value,
  // gradient, Adam's m and v).
  const double h = c.policy.lstm_hidden;
  const double input = row - kRobotFeatures;
  double weights = 4.0 * h * (input + h + 1.0);
  for (const std::vector<int>* layers : {&c.policy.policy_layers, &c.policy.value_layers}) {
    double in = h + kRobotFeatures;
    for (int w : *layers) {
      weights += (in + 1.0) * w;
      in = w;
    }
    weights += in + 1.0;  // the output layer (2 or 1 wide, counted once)
  }
  m.network_bytes = 4.0 * kFloat * weights;
  // A minibatch's forward and backward through the LSTM over the rows and the MLPs.
  double widest = h;
  for (const std::vector<int>* layers : {&c.policy.policy_layers, &c.policy.value_layers}) {
    for (int w : *layers) widest = std::max(widest, static_cast<double>(w));
  }
  m.batch_bytes = kFloat * static_cast<double>(c.ppo.batch_size) *
                  (rows * (row + 12.0 * h) + 8.0 * widest);
  return m;
}

void check_training_memory(const ExperimentConfig& c, double limit) {
  if (limit < 0.0) limit = physical_memory_bytes();
  const MemoryEstimate m = training_memory(c);
  if (m.total() <= limit) return;
  throw std::invalid_argument(
      "this config needs about " + gib(m.total()) + " to train, more than the " + gib(limit) +
      " of memory here: the rollout " + gib(m.rollout_bytes) +
      " (ppo.n_steps x observation.max_humans x the row size 13 + 5 x observation.history, and "
      "train.num_envs), the network " + gib(m.network_bytes) +
      " (policy.lstm_hidden, policy.policy_layers, policy.value_layers), a minibatch " +
      gib(m.batch_bytes) + " (ppo.batch_size); lower the largest of them");
}

}  // namespace sinav::rl
