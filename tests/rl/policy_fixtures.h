// The seeded paper network and temporary model paths shared by the TorchScript tests
// (export in policy_test.cc, loading in policy_file_test.cc). Includes libtorch.
#pragma once

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "rl/policy.h"

namespace sinav::rl::test {

constexpr int kRow = 88;  // values per row for k = 15

// The paper's network on k = 15 rows, seeded.
inline ActorCritic make_model() {
  torch::manual_seed(7);
  return ActorCritic(PolicyConfig{}, kRow);
}

inline std::string temp_path(const std::string& name) {
  return std::string(::testing::TempDir()) + "/sinav_rl_" + name;
}

}  // namespace sinav::rl::test
