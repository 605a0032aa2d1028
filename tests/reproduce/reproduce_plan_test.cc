#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <variant>

#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/reproduce/reproduce.h"

namespace sinav {
namespace {

const std::string kConfigs = std::string(SINAV_SOURCE_DIR) + "/configs";

TEST(ReproduceBudget, NamesItsStepsAndSeeds) {
  const ReproduceOptions quick = reproduce_budget("quick");
  const ReproduceOptions paper = reproduce_budget("paper");
  EXPECT_EQ(quick.steps_per_run, 2'000'000);
  EXPECT_EQ(quick.seeds, 1);
  EXPECT_EQ(paper.steps_per_run, 2'000'000);
  EXPECT_EQ(paper.seeds, 3);
  EXPECT_EQ(paper.budget, "paper");
  try {
    reproduce_budget("fast");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'fast'"), std::string::npos) << e.what();
  }
}

ReproduceOptions tiny(int jobs) {
  ReproduceOptions o = reproduce_budget("quick");
  o.steps_per_run = 2048;
  o.seeds = 2;
  o.jobs = jobs;
  o.envs = 4;
  o.out_dir = "/tmp/out";
  o.config_dir = kConfigs;
  return o;
}

TEST(PlanReproduction, EveryMethodAndSeedWithTheBudgetApplied) {
  const std::vector<ReproduceRun> runs = plan_reproduction(tiny(2));
  ASSERT_EQ(runs.size(), reproduce_methods().size() * 2);
  for (size_t i = 0; i < runs.size(); ++i) {
    const ReproduceRun& r = runs[i];
    EXPECT_EQ(r.method, i / 2);
    EXPECT_EQ(r.seed, static_cast<int>(i % 2));
    EXPECT_EQ(r.dir, std::string("/tmp/out/train/") + reproduce_methods()[r.method].key + "_seed" +
                         std::to_string(r.seed));
    EXPECT_EQ(r.config.train.total_steps, 2048);
    EXPECT_EQ(r.config.train.seed, static_cast<uint64_t>(r.seed));
    EXPECT_EQ(r.config.train.num_envs, 4);
    EXPECT_EQ(r.config.train.threads, 1) << "parallel trainings get one thread each";
  }
  // The shipped SI config trains on Table I's reward from step 0 (docs/learning.md), and a
  // budget keeps it so.
  const ExperimentConfig si = load_experiment_config(kConfigs + "/socially_integrated.yaml");
  EXPECT_EQ(si.train.reward_warmup_steps, 0);
  const ReproduceRun& si_run = runs[2 * 2];
  ASSERT_STREQ(reproduce_methods()[si_run.method].key, "si");
  EXPECT_EQ(si_run.config.train.reward_warmup_steps, 0);
}

TEST(PlanReproduction, OneJobKeepsTheConfigsThreads) {
  const ExperimentConfig shipped = load_experiment_config(kConfigs + "/socially_aware_k0.yaml");
  const std::vector<ReproduceRun> runs = plan_reproduction(tiny(1));
  EXPECT_EQ(runs.front().config.train.threads, shipped.train.threads);
}

TEST(PlanReproduction, AMissingConfigDirectoryIsNamed) {
  ReproduceOptions o = tiny(1);
  o.config_dir = "/nonexistent_sinav_configs";
  try {
    plan_reproduction(o);
    FAIL() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_sinav_configs"), std::string::npos)
        << e.what();
  }
}

TEST(ScenarioInWorld, TakesTheTrainedWorldAndKeepsItsProxemics) {
  ExperimentConfig cfg =
      load_experiment_config(kConfigs + "/socially_integrated.yaml",
                             {"scenario.circle_radius=5.5", "sim.human_robot_space=0.25"});
  const ScenarioSpec he = scenario_in_world("circle_crossing_he", cfg);
  const auto* circle = std::get_if<CircleCrossing>(&he.kind);
  ASSERT_NE(circle, nullptr);
  EXPECT_EQ(circle->radius, 5.5);
  EXPECT_EQ(circle->proxemics,
            std::get<CircleCrossing>(named_scenario("circle_crossing_he").kind).proxemics);
  EXPECT_EQ(he.sim.human_robot_space, 0.25);
  const ScenarioSpec passing = scenario_in_world("passing_prox", cfg);
  EXPECT_TRUE(std::holds_alternative<Passing>(passing.kind));
  EXPECT_EQ(passing.sim.human_robot_space, 0.25);
}

TEST(DescribeReproduction, WorldAndDeviationsFollowTheConfig) {
  const ExperimentConfig si = load_experiment_config(kConfigs + "/socially_integrated.yaml");
  const ExperimentConfig k0 = load_experiment_config(kConfigs + "/socially_aware_k0.yaml");
  // The shipped configs have no schedule (the report names their log-std itself).
  EXPECT_TRUE(describe_deviations("SI", si).empty());
  EXPECT_TRUE(describe_deviations("SA", k0).empty());
  const ExperimentConfig warm = load_experiment_config(
      kConfigs + "/socially_integrated.yaml", {"train.reward_warmup_steps=1000000"});
  const std::vector<std::string> warm_lines = describe_deviations("SI", warm);
  ASSERT_EQ(warm_lines.size(), 1u);
  EXPECT_NE(warm_lines[0].find("first 50% of training"), std::string::npos) << warm_lines[0];
  const ExperimentConfig standing =
      load_experiment_config(kConfigs + "/socially_aware_k0.yaml", {"sim.human_at_goal=stop"});
  EXPECT_NE(describe_world(k0).find("walk on from their goals"), std::string::npos);
  EXPECT_NE(describe_world(standing).find("stand at their goals"), std::string::npos);
}

}  // namespace
}  // namespace sinav
