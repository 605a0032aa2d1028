#include "rl/gae.h"

#include <gtest/gtest.h>

#include <vector>

namespace sinav::rl {
namespace {

// Hand-computed with gamma = lambda = 0.5; env 0's episode ends at step 1 (no bootstrap across
// it), env 1's episode ends at the last step (last_values ignored).
TEST(Gae, HandComputedWithTerminalSteps) {
  const int T = 3, N = 2;
  // (t, n) row-major
  const std::vector<float> rewards = {1, 1, 2, 1, 3, 1};
  const std::vector<float> values = {0.5f, 0, 1, 0, 1.5f, 0};
  const std::vector<uint8_t> dones = {0, 0, 1, 0, 0, 1};
  const std::vector<float> last = {2, 100};
  std::vector<float> adv(T * N), ret(T * N);
  compute_gae(rewards.data(), values.data(), dones.data(), last.data(), T, N, 0.5, 0.5, adv.data(),
              ret.data());
  // env 0: t=2: 3 + 0.5*2 - 1.5 = 2.5; t=1 (terminal): 2 - 1 = 1; t=0: 1 + 0.5*1 - 0.5 +
  // 0.25 * 1 = 1.25.
  EXPECT_FLOAT_EQ(adv[0 * N + 0], 1.25f);
  EXPECT_FLOAT_EQ(adv[1 * N + 0], 1.0f);
  EXPECT_FLOAT_EQ(adv[2 * N + 0], 2.5f);
  EXPECT_FLOAT_EQ(ret[0 * N + 0], 1.75f);
  EXPECT_FLOAT_EQ(ret[1 * N + 0], 2.0f);
  EXPECT_FLOAT_EQ(ret[2 * N + 0], 4.0f);
  // env 1 (values 0, rewards 1, terminal at t=2): deltas 1; adv2 = 1, adv1 = 1 + 0.25 = 1.25,
  // adv0 = 1 + 0.25 * 1.25 = 1.3125.
  EXPECT_FLOAT_EQ(adv[2 * N + 1], 1.0f);
  EXPECT_FLOAT_EQ(adv[1 * N + 1], 1.25f);
  EXPECT_FLOAT_EQ(adv[0 * N + 1], 1.3125f);
}

TEST(Gae, LambdaOneIsDiscountedReturnMinusValue) {
  const std::vector<float> rewards = {1, 1, 1, 1};
  const std::vector<float> values = {0.3f, 0.2f, 0.1f, 0.4f};
  const std::vector<uint8_t> dones = {0, 0, 0, 0};
  const std::vector<float> last = {2};
  std::vector<float> adv(4), ret(4);
  compute_gae(rewards.data(), values.data(), dones.data(), last.data(), 4, 1, 0.9, 1.0, adv.data(),
              ret.data());
  const double g = 0.9;
  const double mc0 = 1 + g + g * g + g * g * g + g * g * g * g * 2;
  EXPECT_NEAR(ret[0], mc0, 1e-5);
  EXPECT_NEAR(adv[0], mc0 - 0.3, 1e-5);
}

}  // namespace
}  // namespace sinav::rl
