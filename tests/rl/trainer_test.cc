#include "rl/trainer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "rl/rl_fixtures.h"
#include "sinav/policy_runner.h"

namespace sinav::rl {
namespace {
namespace fs = std::filesystem;
using test::fresh_dir;
using test::read_bytes;
using test::tiny_config;

std::vector<std::string> csv_rows_without_fps(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    // drop column 8 (fps): it is wall-clock
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    std::string joined;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i != 7) joined += cells[i] + ",";
    }
    rows.push_back(joined);
  }
  return rows;
}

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

TEST(Trainer, ResumeAfterKillReachesTheSameParameters) {
  const ExperimentConfig c = tiny_config();  // 4 updates, checkpoint every 2
  std::ostringstream quiet;
  TrainOptions full;
  full.out_dir = fresh_dir("full");
  full.log = &quiet;
  const TrainOutcome a = run_training(c, full);
  EXPECT_EQ(a.updates, 4);

  TrainOptions killed = full;
  killed.out_dir = fresh_dir("killed");
  killed.stop_after_updates = 3;  // dies after update 3; the last checkpoint is from update 2
  const TrainOutcome k = run_training(c, killed);
  EXPECT_TRUE(k.killed);
  EXPECT_NE(latest_checkpoint(killed.out_dir + "/checkpoints").find("ckpt_000000001024"),
            std::string::npos);
  TrainOptions resumed = killed;
  resumed.stop_after_updates = -1;
  resumed.resume = true;
  const TrainOutcome b = run_training(c, resumed);
  EXPECT_EQ(b.updates, 4);

  Trainer ta(c), tb(c);
  ta.load_checkpoint(latest_checkpoint(full.out_dir + "/checkpoints"));
  tb.load_checkpoint(latest_checkpoint(killed.out_dir + "/checkpoints"));
  EXPECT_EQ(ta.steps(), 2048);
  EXPECT_EQ(ta.flat_parameters(), tb.flat_parameters());
  // progress.csv: the killed run's row for update 3 was dropped and written again.
  EXPECT_EQ(csv_rows_without_fps(full.out_dir + "/progress.csv"),
            csv_rows_without_fps(killed.out_dir + "/progress.csv"));
  EXPECT_EQ(csv_rows_without_fps(full.out_dir + "/progress.csv").size(), 5u);
  EXPECT_TRUE(fs::exists(killed.out_dir + "/model.pt"));
  EXPECT_TRUE(fs::exists(killed.out_dir + "/summary.json"));
  EXPECT_TRUE(fs::exists(killed.out_dir + "/config.yaml"));

  // The exported model acts like the trained one.
  std::unique_ptr<PolicyRunner> runner = PolicyRunner::load(full.out_dir + "/model.pt");
  std::vector<float> obs(c.env.observation.obs_size(), 0.5f), mask(1, 1.0f), act(2);
  runner->act(obs.data(), mask.data(), 1, act.data());
  const std::vector<float> live = ta.act_deterministic(obs, mask, 1);
  EXPECT_NEAR(act[0], std::clamp(live[0], -1.0f, 1.0f), 1e-5);
  EXPECT_NEAR(act[1], std::clamp(live[1], -1.0f, 1.0f), 1e-5);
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

TEST(Trainer, RefusesADirectoryHoldingAnotherRun) {
  ExperimentConfig c = tiny_config();
  c.train.total_steps = 512;
  std::ostringstream quiet;
  TrainOptions opt;
  opt.out_dir = fresh_dir("refuse");
  opt.log = &quiet;
  run_training(c, opt);
  EXPECT_THROW(
      {
        try {
          run_training(c, opt);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("holds another run"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  opt.force = true;
  EXPECT_NO_THROW(run_training(c, opt));
  // Resume with another config is refused, naming the checkpoint.
  ExperimentConfig other = c;
  other.ppo.learning_rate = 1e-3;
  other.train.total_steps = 1024;
  opt.force = false;
  opt.resume = true;
  try {
    run_training(other, opt);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another configuration"), std::string::npos) << e.what();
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

// train.converge_*: a resumed run rebuilds its streak from progress.csv, so a run whose last
// updates already met the criterion stops at once, writes its model and says it converged.
TEST(Trainer, ConvergedRunStopsAndAResumeKeepsTheStreak) {
  ExperimentConfig c = tiny_config();
  c.train.converge_success_rate = 0.5;
  c.train.converge_updates = 2;
  std::ostringstream quiet;
  TrainOptions o;
  o.out_dir = fresh_dir("converge");
  o.log = &quiet;
  const TrainOutcome first = run_training(c, o);
  const std::string csv = o.out_dir + "/progress.csv";
  // Rewrite the success column as if the last two updates had succeeded every time.
  std::istringstream in(read_bytes(csv));
  std::string header, line, out;
  std::getline(in, header);
  out = header + "\n";
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_GE(rows.size(), 2u);
  for (size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::string> cells;
    std::stringstream row(rows[r]);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (r + 2 >= rows.size()) cells[2] = "1.0000";  // success_rate
    else cells[2] = "0.0000";
    for (size_t k = 0; k < cells.size(); ++k) out += (k ? "," : "") + cells[k];
    out += "\n";
  }
  std::ofstream(csv) << out;
  TrainOptions resumed = o;
  resumed.resume = true;
  c.train.total_steps = 8 * first.steps;  // not part of the fingerprint
  const TrainOutcome again = run_training(c, resumed);
  EXPECT_EQ(again.steps, first.steps);  // no update: the streak was already 2
  const std::string summary = read_bytes(o.out_dir + "/summary.json");
  EXPECT_NE(summary.find("\"converged\": true"), std::string::npos) << summary;
}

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
