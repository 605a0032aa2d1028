// validate() of the config structs (src/env/config_validate.cc): each message names the key path
// and the allowed range, and the cross-field checks name both keys.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "error_of.h"
#include "sinav/config/experiment_config.h"

namespace sinav {
namespace {

using test::error_of;

TEST(ConfigValidate, MessagesNameTheKeyPath) {
  RewardWeights w;
  w.r_si = -1.0;
  EXPECT_EQ(error_of([&] { w.validate(); }), "reward.r_si = -1 is out of range (allowed: > 0 m)");
  ObservationConfig o;
  o.max_humans = 0;
  EXPECT_EQ(error_of([&] { o.validate(); }),
            "observation.max_humans = 0 is out of range (allowed: 1 to 4096)");
  EnvConfig env;
  env.scenario.humans.v_pref_min = 2.0;  // > max
  EXPECT_NE(error_of([&] { env.validate(); }).find("scenario.humans_distribution.v_pref"),
            std::string::npos);
  ExperimentConfig x;
  EXPECT_EQ(error_of([&] { x.validate(); }), "");
  x.train.num_envs = 3;
  EXPECT_EQ(error_of([&] { x.validate(); }),
            "ppo.n_steps = 2048 must be divisible by train.num_envs = 3");
  x.train.num_envs = 16;
  x.policy.activation = static_cast<Activation>(7);
  EXPECT_NE(error_of([&] { x.validate(); }).find("policy.activation"), std::string::npos);
}

}  // namespace
}  // namespace sinav
