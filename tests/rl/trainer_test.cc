#include "sinav/rl/trainer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "rl/rl_fixtures.h"
#include "sinav/env/policy_runner.h"
#include "sinav/rl/torch_setup.h"

namespace sinav::rl {
namespace {
namespace fs = std::filesystem;
using test::fresh_dir;
using test::tiny_config;

TEST(Trainer, TinyTaskIsLearned) {
  // The tiny task tests the learning machinery, not Table I: with 2 epochs at lr 3e-4 it takes
  // minutes, with SB3's default 10 epochs at 1e-3 seconds.
  ExperimentConfig c = tiny_config();
  c.ppo.n_epochs = 10;
  c.ppo.learning_rate = 1e-3;
  Trainer trainer(c);
  const auto t0 = std::chrono::steady_clock::now();
  ProgressRow row;
  double seconds = 0;
  while (trainer.steps() < 200'000) {
    row = trainer.iterate();
    if (row.success_rate >= 0.95 && row.episodes >= 200) break;
  }
  // A step budget, not a time limit, so the outcome does not depend on the machine's load
  // (about 14 k steps, a few seconds, are needed here).
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("tiny task: success %.2f after %lld steps, %.1f s\n", row.success_rate,
              static_cast<long long>(row.step), seconds);
  EXPECT_GE(row.success_rate, 0.9);
}

TEST(Trainer, CheckpointRoundTripContinuesIdentically) {
  const ExperimentConfig c = tiny_config();
  Trainer a(c);
  a.iterate();
  a.iterate();
  const std::string path = fresh_dir("roundtrip") + ".pt";
  a.save_checkpoint(path);
  Trainer b(tiny_config());
  b.load_checkpoint(path);
  EXPECT_EQ(b.steps(), a.steps());
  EXPECT_EQ(b.updates(), 2);
  EXPECT_EQ(a.flat_parameters(), b.flat_parameters());
  const ProgressRow ra = a.iterate(), rb = b.iterate();
  EXPECT_EQ(ra.episodes, rb.episodes);
  EXPECT_EQ(ra.policy_loss, rb.policy_loss);
  EXPECT_EQ(a.flat_parameters(), b.flat_parameters());  // model, optimizer, RNG and envs
}

TEST(Trainer, RewardWarmupChangesTrainingAndResumesExactly) {
  ExperimentConfig c = tiny_config();
  c.train.reward_warmup_steps = 4096;  // the preferred-speed term fades out over 8 updates
  Trainer plain(tiny_config()), a(c);
  plain.iterate();
  a.iterate();
  EXPECT_NE(plain.flat_parameters(), a.flat_parameters());  // another reward, another update
  a.iterate();
  const std::string path = fresh_dir("warmup") + ".pt";
  a.save_checkpoint(path);
  Trainer b(c);
  b.load_checkpoint(path);  // the warm-up weights follow from the step count
  a.iterate();
  b.iterate();
  EXPECT_EQ(a.flat_parameters(), b.flat_parameters());
  Trainer other(tiny_config());
  EXPECT_THROW(other.load_checkpoint(path), std::runtime_error);  // part of the fingerprint
}

TEST(Trainer, TwoUpdateThreadsAreDeterministicAndResumeExactly) {
  ExperimentConfig c = tiny_config();
  c.train.threads = 2;
  Trainer a(c), b(c);
  a.iterate();
  b.iterate();
  EXPECT_EQ(a.flat_parameters(), b.flat_parameters());
  const std::string path = fresh_dir("threads2") + ".pt";
  a.save_checkpoint(path);
  Trainer r(c);
  r.load_checkpoint(path);
  a.iterate();
  r.iterate();
  EXPECT_EQ(a.flat_parameters(), r.flat_parameters());
  // A single-threaded update of the same data differs only in rounding.
  ExperimentConfig c1 = tiny_config();
  Trainer one(c1);
  one.iterate();
  const std::vector<float> p1 = one.flat_parameters(), p2 = b.flat_parameters();
  ASSERT_EQ(p1.size(), p2.size());
  double worst = 0;
  for (size_t i = 0; i < p1.size(); ++i) worst = std::max(worst, double(std::abs(p1[i] - p2[i])));
  EXPECT_LT(worst, 1e-4);
}

// One seed, one model, bit for bit, on each thread count: the threads take the minibatches'
// items in whatever order they come free (and the calling thread takes them all while that is
// faster), which must never show in the parameters. The kernels that ran are printed: across
// CPUs and paths (nn/isa.h) the bits differ.
TEST(Trainer, OneSeedGivesOneModelBitForBitOnEachThreadCount) {
  std::printf("%s\n", detect_blas().describe().c_str());
  for (int threads : {1, 2}) {
    ExperimentConfig c = tiny_config();
    c.train.threads = threads;
    Trainer a(c), b(c);
    for (int i = 0; i < 3; ++i) {
      a.iterate();
      b.iterate();
    }
    EXPECT_EQ(a.flat_parameters(), b.flat_parameters()) << threads << " threads";
    c.train.seed += 1;
    Trainer other(c);
    other.iterate();
    EXPECT_NE(other.flat_parameters(), a.flat_parameters());
  }
}

TEST(Trainer, NanIsReportedWithTheUpdateNumber) {
  ExperimentConfig c = tiny_config();
  c.env.reward.progress_gain = c.env.reward.progress_loss = 1e38;  // float rewards overflow: NaN
  c.env.reward.timeout = c.env.reward.collision = 1e38;
  Trainer t(c);
  try {
    for (int i = 0; i < 20; ++i) t.iterate();
    GTEST_SKIP() << "did not diverge";
  } catch (const TrainingDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("in update "), std::string::npos) << e.what();
  } catch (const std::invalid_argument& e) {
    FAIL() << "NaN actions reached the env: " << e.what();
  }
}

}  // namespace
}  // namespace sinav::rl

namespace sinav::rl {
namespace {

// The two back ends on the same run: the same initial parameters, rollout noise and minibatches,
// so the curves agree until float rounding (1e-7 per operation) accumulates: after 4 updates of
// the tiny task the parameters differ by < 1e-3 and the episode counts and rates are the same.
TEST(Backends, FusedAndTorchTrainTheSameCurve) {
  ExperimentConfig fused = tiny_config(), torch = tiny_config();
  fused.train.backend = TrainBackend::kFused;
  torch.train.backend = TrainBackend::kTorch;
  Trainer a(fused), b(torch);
  EXPECT_EQ(a.flat_parameters(), b.flat_parameters());  // the same initialisation
  for (int u = 0; u < 4; ++u) {
    const ProgressRow ra = a.iterate(), rb = b.iterate();
    EXPECT_EQ(ra.episodes, rb.episodes) << "update " << u;
    EXPECT_NEAR(ra.success_rate, rb.success_rate, 1e-9) << "update " << u;
    EXPECT_NEAR(ra.ep_return_mean, rb.ep_return_mean, 1e-3) << "update " << u;
    EXPECT_NEAR(ra.value_loss, rb.value_loss, 1e-3 * std::max(1.0, std::fabs(rb.value_loss)));
  }
  const std::vector<float> pa = a.flat_parameters(), pb = b.flat_parameters();
  double worst = 0;
  for (size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, double(std::abs(pa[i] - pb[i])));
  EXPECT_LT(worst, 1e-3);
}

TEST(Backends, TorchBackendResumesExactly) {
  ExperimentConfig c = tiny_config();
  c.train.backend = TrainBackend::kTorch;
  Trainer a(c);
  a.iterate();
  const std::string path = fresh_dir("torch_resume") + ".bin";
  a.save_checkpoint(path);
  Trainer r(c);
  r.load_checkpoint(path);
  a.iterate();
  r.iterate();
  EXPECT_EQ(a.flat_parameters(), r.flat_parameters());
}

}  // namespace
}  // namespace sinav::rl

namespace sinav::rl {
namespace {

TEST(Trainer, InitialParametersDependOnTheSeedOnlyWhenBuiltInParallel) {
  // sinav reproduce builds trainers on several threads at once; libtorch's initialisers share one
  // global generator, so without the lock in learner_torch.cc the runs would swap draws.
  ExperimentConfig a = tiny_config(), b = tiny_config();
  a.train.seed = 11;
  b.train.seed = 12;
  const std::vector<float> pa = Trainer(a).flat_parameters(), pb = Trainer(b).flat_parameters();
  ASSERT_NE(pa, pb);
  for (int round = 0; round < 4; ++round) {
    std::vector<std::vector<float>> got(8);
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) {
      threads.emplace_back([&, t] { got[t] = Trainer(t % 2 ? b : a).flat_parameters(); });
    }
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < 8; ++t) EXPECT_EQ(got[t], t % 2 ? pb : pa) << "round " << round << " thread " << t;
  }
}

}  // namespace
}  // namespace sinav::rl
