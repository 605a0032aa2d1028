// Small networks and random inputs shared by the fused network's tests.
#pragma once

#include <vector>

#include "nn/actor_critic.h"
#include "sinav/base/rng.h"

namespace sinav::nn::test {

// 3 rows of 10 values, LSTM 4, a one-layer policy head and a two-layer value head.
inline NetShape small_shape(bool use_tanh) {
  NetShape s;
  s.rows = 3;
  s.row_size = 10;
  s.hidden = 4;
  s.policy_layers = {5};
  s.value_layers = {6, 3};
  s.tanh = use_tanh;
  return s;
}

// n normal values times scale.
inline std::vector<float> random_vector(Rng& rng, size_t n, double scale) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(scale * rng.normal());
  return v;
}

}  // namespace sinav::nn::test
