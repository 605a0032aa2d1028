// The sweep report (src/report/sweep_report.cc) over run directories in every state: finished
// cells enter the statistics, unfinished ones are named, convergence follows the run's criterion.
#include "sinav/report/sweep_report.h"

#include "sinav/io/config_yaml.h"
#include "sinav/io/run_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sinav {
namespace {

namespace fs = std::filesystem;

class SweepReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinav_sweep_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "a.yaml")
        << "train: {total_steps: 4096, converge_success_rate: 0.9, converge_updates: 2}\n";
    std::ofstream(dir_ / "plan.yaml") << "name: t\nout: " << (dir_ / "out").string()
                                      << "\nconfigs: [a.yaml]\nseeds: 3\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A cell's run directory as `sinav train` leaves it: its config, the curve and, once done,
  // the summary.
  void cell(int seed, const std::string& success_rates, bool done) {
    const SweepPlan plan = load_sweep_plan((dir_ / "plan.yaml").string());
    const SweepCell c = plan.cell(seed);
    const fs::path d = c.run_dir;
    fs::create_directories(d);
    std::ofstream(d / "config.yaml") << experiment_config_to_yaml(sweep_cell_config(c));
    std::ofstream csv(d / "progress.csv");
    csv << "step,episodes,success_rate\n";
    int step = 0;
    for (size_t k = 0; k < success_rates.size(); k += 5) {
      step += 2048;
      csv << step << ",10," << success_rates.substr(k, 4) << "\n";
    }
    if (done) {
      RunSummary s;
      s.steps = sweep_cell_config(c).train.total_steps;  // it ran to its budget
      s.wall_seconds_this_process = 120;
      std::ofstream(d / "summary.json") << run_summary_json(s);
    }
  }
  fs::path dir_;
};

TEST_F(SweepReport, FinishedCellsAreAggregatedAndTheOthersNamed) {
  cell(0, "0.50 0.95 0.96", true);  // converged at step 6144 (0.9 held for 2 updates)
  cell(1, "0.70", true);            // finished, not converged
  cell(2, "0.10 0.20", false);      // partial
  const SweepPlan plan = load_sweep_plan((dir_ / "plan.yaml").string());
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(0)), SweepCellState::kDone);
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(2)), SweepCellState::kPartial);
  const ReportPage page = write_sweep_report(plan);
  ASSERT_EQ(page.tables.size(), 1u);
  const ReportTable& t = page.tables[0];
  ASSERT_EQ(t.rows.size(), 1u);
  const std::vector<std::string>& row = t.rows[0];
  EXPECT_EQ(row[0], "a");
  EXPECT_EQ(row[2], "2/3");
  EXPECT_EQ(row[3].rfind("0.830 ± ", 0), 0u) << row[3];  // mean of 0.96 and 0.70
  EXPECT_EQ(row[4], "1/2");
  EXPECT_EQ(row[5], "0.01");  // the one converged run, at 6144 steps
  EXPECT_EQ(row[7].rfind("2.0", 0), 0u) << row[7];  // minutes
  EXPECT_NE(t.note.find("2 (a, base, seed 2, partial)"), std::string::npos) << t.note;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "success_curves.png"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.md"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report.html"));
}

TEST_F(SweepReport, NothingFinishedGivesDashes) {
  const SweepPlan plan = load_sweep_plan((dir_ / "plan.yaml").string());
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(1)), SweepCellState::kPending);
  const ReportPage page = write_sweep_report(plan);
  EXPECT_EQ(page.tables[0].rows[0][2], "0/3");
  EXPECT_EQ(page.tables[0].rows[0][3], "–");
  EXPECT_TRUE(page.figures.empty());
  EXPECT_STREQ(sweep_cell_state_name(SweepCellState::kPending), "pending");
}

// A cell is done only if its run is of the cell's config: change the plan's overrides and the
// old run is stale, named with the key that differs, and left out of the statistics.
TEST_F(SweepReport, ARunOfAnotherConfigIsStale) {
  cell(0, "0.50 0.95 0.96", true);
  std::ofstream(dir_ / "plan.yaml") << "name: t\nout: " << (dir_ / "out").string()
                                    << "\nconfigs: [a.yaml]\nseeds: 3\nset: [reward.R_v=0]\n";
  const SweepPlan changed = load_sweep_plan((dir_ / "plan.yaml").string());
  const SweepCellStatus s = sweep_cell_status(changed, changed.cell(0));
  EXPECT_EQ(s.state, SweepCellState::kStale);
  EXPECT_NE(s.why.find("reward.R_v"), std::string::npos) << s.why;
  const ReportPage page = write_sweep_report(changed);
  EXPECT_EQ(page.tables[0].rows[0][2], "0/3");
  EXPECT_NE(page.tables[0].note.find("stale"), std::string::npos) << page.tables[0].note;
}

// A summary of "{}" or garbage, or a progress.csv with its header only, is damage, not a finished
// run (they used to count as finished with success 0).
TEST_F(SweepReport, DamagedCellsAreNamedAndLeftOut) {
  cell(0, "0.50 0.95 0.96", true);
  cell(1, "0.70", true);
  const SweepPlan plan = load_sweep_plan((dir_ / "plan.yaml").string());
  std::ofstream(fs::path(plan.cell(0).run_dir) / "summary.json") << "{}";
  std::ofstream(fs::path(plan.cell(1).run_dir) / "progress.csv") << "step,episodes,success_rate\n";
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(0)), SweepCellState::kDamaged);
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(1)), SweepCellState::kDamaged);
  std::ofstream(fs::path(plan.cell(0).run_dir) / "summary.json") << "garbage";
  EXPECT_EQ(sweep_cell_state(plan, plan.cell(0)), SweepCellState::kDamaged);
  const ReportPage page = write_sweep_report(plan);
  EXPECT_EQ(page.tables[0].rows[0][2], "0/3");
  EXPECT_NE(page.tables[0].note.find("damaged"), std::string::npos) << page.tables[0].note;
}

}  // namespace
}  // namespace sinav
