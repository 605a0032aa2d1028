// The training memory estimate (src/rl/memory_estimate.cc): configs in range but too large for
// the machine fail before allocating, naming the keys (they ended in std::bad_alloc), and the
// paper's config is far below any machine's memory.
#include "rl/memory_estimate.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace sinav::rl {
namespace {

TEST(MemoryEstimate, ThePapersConfigIsSmallAndGrowsWithTheKeysNamed) {
  ExperimentConfig c;
  const MemoryEstimate paper = training_memory(c);
  EXPECT_LT(paper.total(), 512.0 * 1024 * 1024);  // well under 0.5 GiB
  EXPECT_GT(paper.network_bytes, 4.0 * 4 * 100000);  // the paper's network has ~0.2 M weights
  ExperimentConfig big_history = c;
  big_history.env.observation.history = 1000;
  EXPECT_GT(training_memory(big_history).rollout_bytes, 50.0 * paper.rollout_bytes);
  ExperimentConfig big_lstm = c;
  big_lstm.policy.lstm_hidden = 65536;
  EXPECT_GT(training_memory(big_lstm).network_bytes, 64.0 * 1024 * 1024 * 1024);
}

TEST(MemoryEstimate, TooLargeForTheLimitNamesTheKeys) {
  ExperimentConfig c;
  EXPECT_NO_THROW(check_training_memory(c, 1024.0 * 1024 * 1024));
  c.ppo.n_steps = 1 << 30;
  try {
    check_training_memory(c, 24.0 * 1024 * 1024 * 1024);
    FAIL() << "2^30 steps per rollout passed";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ppo.n_steps"), std::string::npos) << what;
    EXPECT_NE(what.find("observation.history"), std::string::npos) << what;
    EXPECT_NE(what.find("GiB"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sinav::rl
