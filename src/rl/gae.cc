#include "rl/gae.h"

namespace sinav::rl {

void compute_gae(const float* rewards, const float* values, const uint8_t* dones,
                 const float* last_values, int steps, int envs, double gamma, double lambda,
                 float* advantages, float* returns) {
  for (int n = 0; n < envs; ++n) {
    double next_adv = 0.0;
    for (int t = steps - 1; t >= 0; --t) {
      const int i = t * envs + n;
      const double not_done = dones[i] ? 0.0 : 1.0;
      const double next_value = t + 1 < steps ? values[i + envs] : last_values[n];
      const double delta = rewards[i] + gamma * next_value * not_done - values[i];
      next_adv = delta + gamma * lambda * not_done * next_adv;
      advantages[i] = static_cast<float>(next_adv);
      returns[i] = static_cast<float>(next_adv + values[i]);
    }
  }
}

}  // namespace sinav::rl
