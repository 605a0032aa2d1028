// A training run's directory (src/rl/training_run.cc, `sinav train`): a killed run resumes to the
// same parameters, a directory holding another run is refused, a converged run stops and a resume
// keeps its streak.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rl/rl_fixtures.h"
#include "sinav/io/run_dir.h"
#include "sinav/rl/policy_file.h"
#include "sinav/rl/trainer.h"

namespace sinav::rl {
namespace {
namespace fs = std::filesystem;
using test::fresh_dir;
using test::read_bytes;
using test::tiny_config;

// The rows of progress.csv without column 8 (fps, wall-clock).
std::vector<std::string> csv_rows_without_fps(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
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

TEST(TrainingRun, ResumeAfterKillReachesTheSameParameters) {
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
  std::unique_ptr<PolicyRunner> runner = load_policy_runner(full.out_dir + "/model.pt");
  std::vector<float> obs(c.env.observation.obs_size(), 0.5f), mask(1, 1.0f), act(2);
  runner->act(obs.data(), mask.data(), 1, act.data());
  const std::vector<float> live = ta.act_deterministic(obs, mask, 1);
  EXPECT_NEAR(act[0], std::clamp(live[0], -1.0f, 1.0f), 1e-5);
  EXPECT_NEAR(act[1], std::clamp(live[1], -1.0f, 1.0f), 1e-5);
}

TEST(TrainingRun, RefusesADirectoryHoldingAnotherRun) {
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

// train.converge_*: a resumed run rebuilds its streak from progress.csv, so a run whose last
// updates already met the criterion stops at once, writes its model and says it converged.
TEST(TrainingRun, ConvergedRunStopsAndAResumeKeepsTheStreak) {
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

// Resuming a run that already finished leaves its summary as it was (it used to be rewritten
// with this process's empty statistics: episodes 0, return 0); a damaged summary is rebuilt from
// progress.csv's last row.
TEST(TrainingRun, ResumingAFinishedRunKeepsItsSummary) {
  const ExperimentConfig c = tiny_config();
  std::ostringstream quiet;
  TrainOptions o;
  o.out_dir = fresh_dir("finished");
  o.log = &quiet;
  run_training(c, o);
  const std::string before = read_bytes(o.out_dir + "/summary.json");
  const RunSummary finished = read_run_summary(o.out_dir + "/summary.json");
  ASSERT_GT(finished.episodes, 0);
  TrainOptions again = o;
  again.resume = true;
  const TrainOutcome r = run_training(c, again);
  EXPECT_EQ(r.steps, finished.steps);
  EXPECT_EQ(read_bytes(o.out_dir + "/summary.json"), before);

  std::ofstream(o.out_dir + "/summary.json") << "{}";
  run_training(c, again);
  const RunSummary rebuilt = read_run_summary(o.out_dir + "/summary.json");
  EXPECT_EQ(rebuilt.steps, finished.steps);
  EXPECT_EQ(rebuilt.episodes, finished.episodes);
  EXPECT_NEAR(rebuilt.success_rate, finished.success_rate, 1e-4);  // the CSV keeps 4 digits
}

// A resume that would lose history is refused (progress.csv deleted); one asking for fewer steps
// than the run has ends the run where it is, and says so.
TEST(TrainingRun, AResumeThatWouldLoseHistoryIsRefusedAndFewerStepsEndTheRun) {
  ExperimentConfig c = tiny_config();
  std::ostringstream log;
  TrainOptions o;
  o.out_dir = fresh_dir("lose_history");
  o.log = &log;
  const TrainOutcome first = run_training(c, o);
  TrainOptions again = o;
  again.resume = true;
  ExperimentConfig fewer = c;
  fewer.train.total_steps = c.train.total_steps / 2;
  fs::remove(o.out_dir + "/summary.json");
  const TrainOutcome ended = run_training(fewer, again);
  EXPECT_EQ(ended.steps, first.steps);
  EXPECT_NE(log.str().find("steps already"), std::string::npos) << log.str();
  EXPECT_TRUE(fs::exists(o.out_dir + "/summary.json"));
  fs::remove(o.out_dir + "/progress.csv");
  try {
    run_training(c, again);
    FAIL() << "a resume without progress.csv was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("progress.csv is missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sinav::rl
