// Generalised advantage estimation (Schulman et al. 2016) on plain float arrays. No libtorch, so
// it is easy to test against hand-computed numbers.
#pragma once

#include <cstdint>

namespace sinav::rl {

// Arrays are (steps, envs), row-major: element (t, n) at t * envs + n.
//   rewards, values, dones: what happened at step t (dones[t, n] = 1: the episode of env n ended
//   with step t, so step t + 1 is the first step of a new episode and is not bootstrapped).
//   last_values (envs): V of the observation after the last step (used where dones[T-1] = 0).
// Writes advantages and returns (= advantages + values), both (steps, envs).
void compute_gae(const float* rewards, const float* values, const uint8_t* dones,
                 const float* last_values, int steps, int envs, double gamma, double lambda,
                 float* advantages, float* returns);

}  // namespace sinav::rl
