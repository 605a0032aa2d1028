// Sweep plans (src/io/sweep_plan.cc): cells in the documented order with their overrides and run
// directories; a bad plan fails naming the file, the line or the cell.
#include "sinav/io/sweep_plan.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include "error_of.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

using test::error_of;

class SweepPlanFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinav_sweep_plan_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "configs");
    std::ofstream(dir_ / "configs" / "a.yaml") << "train: {total_steps: 4096}\n";
    std::ofstream(dir_ / "configs" / "b.yaml") << "reward: {R_v: 0.1}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string plan(const std::string& text) {
    const std::string path = (dir_ / "plan.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

TEST_F(SweepPlanFile, CellsAreConfigThenVariantThenSeed) {
  const SweepPlan p = load_sweep_plan(
      plan("name: demo\nout: out/demo\nconfigs: [configs/a.yaml, configs/b.yaml]\nseeds: [3, 7]\n"
           "set: [train.threads=1]\nvariants:\n  - {name: rv}\n  - {name: no_rv, set: "
           "[reward.R_v=0]}\n"));
  EXPECT_EQ(p.name, "demo");
  ASSERT_EQ(p.num_cells(), 2 * 2 * 2);
  const SweepCell c5 = p.cell(5);  // config 1, variant 0, seed index 1
  EXPECT_EQ(c5.index, 5);
  EXPECT_EQ(c5.config_name, "b");
  EXPECT_EQ(c5.variant, "rv");
  EXPECT_EQ(c5.seed, 7u);
  EXPECT_EQ(c5.run_dir, "out/demo/b/rv/seed7");
  const SweepCell c2 = p.cell(2);  // config 0, variant 1, seed index 0
  EXPECT_EQ(c2.variant, "no_rv");
  EXPECT_EQ(c2.overrides,
            std::vector<std::string>({"train.threads=1", "reward.R_v=0", "train.seed=3"}));
  const ExperimentConfig cfg = sweep_cell_config(c2);
  EXPECT_EQ(cfg.env.reward.velocity, 0.0);
  EXPECT_EQ(cfg.train.total_steps, 4096);
  EXPECT_EQ(cfg.train.seed, 3u);
}

TEST_F(SweepPlanFile, ASeedCountMeansSeedsFromZeroAndOneBaseVariant) {
  const SweepPlan p = load_sweep_plan(plan("configs: [configs/a.yaml]\nseeds: 3\n"));
  EXPECT_EQ(p.name, "plan");
  EXPECT_EQ(p.seeds, std::vector<uint64_t>({0, 1, 2}));
  EXPECT_EQ(p.variants, std::vector<std::string>({"base"}));
}

TEST_F(SweepPlanFile, MistakesNameTheLineOrTheCell) {
  EXPECT_EQ(error_of([&] {
              load_sweep_plan(plan("configs: [configs/a.yaml]\nseeds: 2\nsett: []\n"));
            }).find(":3: unknown key 'sett'"),
            dir_.string().size() + std::string("/plan.yaml").size());
  // A plan without configs escaped as yaml-cpp's "invalid node" before the reader's fix.
  EXPECT_NE(error_of([&] { load_sweep_plan(plan("seeds: 2\n")); })
                .find(":1: key 'configs': must be a non-empty list of experiment config files"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load_sweep_plan(plan("configs: [configs/a.yaml]\nseeds: [1, 1]\n"));
            }).find("seed 1 appears twice"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load_sweep_plan(
                  plan("configs: [configs/a.yaml]\nseeds: 1\nvariants:\n"
                       "  - {name: x}\n  - {name: x}\n"));
            }).find("'x' appears twice"),
            std::string::npos);
  const std::string bad_cell = error_of([&] {
    check_sweep_plan(load_sweep_plan(
        plan("configs: [configs/a.yaml]\nseeds: 1\nvariants:\n"
             "  - {name: x, set: [reward.R_vv=1]}\n")));
  });
  EXPECT_NE(bad_cell.find("cell 0 (a, x, seed 0)"), std::string::npos) << bad_cell;
  EXPECT_THROW(load_sweep_plan(plan("configs: [configs/a.yaml]\nseeds: 1\n")).cell(1),
               std::out_of_range);
}

// Cell directories are one plain name per level: a variant named ".." (which mapped two cells
// to one directory) or with a slash is refused, and so is a config whose file stem is not a
// plain name.
TEST_F(SweepPlanFile, NamesThatAreNotPlainDirectoriesAreRefused) {
  for (const char* name : {"..", ".", "a/b", "a b", "x*y"}) {
    const std::string e = error_of([&] {
      load_sweep_plan(plan(std::string("configs: [configs/a.yaml]\nseeds: 1\nvariants:\n"
                                       "  - {name: \"") +
                           name + "\"}\n"));
    });
    EXPECT_NE(e.find("names a run directory"), std::string::npos) << name << ": " << e;
  }
  std::ofstream(dir_ / "configs" / "..yaml") << "";
  EXPECT_NE(error_of([&] { load_sweep_plan(plan("configs: [configs/..yaml]\nseeds: 1\n")); })
                .find("names the run directories"),
            std::string::npos);
}

// `out` is the directory it names: a plan found by fuzz_sweep_plan wrote `runs/../eps/x`, and its
// cells' directories held a "/../".
TEST_F(SweepPlanFile, OutIsTheDirectoryItNames) {
  for (const auto& [out, normal] : std::vector<std::pair<std::string, std::string>>{
           {"runs/../eps/x", "eps/x"}, {"runs/./a/", "runs/a"}, {"a/b/../..", "."}}) {
    const SweepPlan p =
        load_sweep_plan(plan("out: " + out + "\nconfigs: [configs/a.yaml]\nseeds: 1\n"));
    EXPECT_EQ(p.out, normal) << out;
    EXPECT_EQ(p.cell(0).run_dir.find("/../"), std::string::npos) << p.cell(0).run_dir;
  }
}

// A million cells cost nothing to read: cells are made on demand, and a cell's config is loaded
// only when that cell is asked for.
TEST_F(SweepPlanFile, AHugePlanIsReadWithoutItsCells) {
  const SweepPlan p = load_sweep_plan(
      plan("configs: [configs/a.yaml, configs/b.yaml]\nseeds: 100000\nvariants:\n"
           "  - {name: v0}\n  - {name: v1}\n  - {name: v2}\n  - {name: v3}\n  - {name: v4}\n"));
  EXPECT_EQ(p.num_cells(), 1000000);
  const SweepCell last = p.cell(999999);
  EXPECT_EQ(last.config_name, "b");
  EXPECT_EQ(last.variant, "v4");
  EXPECT_EQ(last.seed, 99999u);
  EXPECT_EQ(sweep_cell_config(last).train.seed, 99999u);
}

}  // namespace
}  // namespace sinav
