#include "sinav/report/sweep_report.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sinav/base/files.h"
#include "sinav/eval/adaptation_report.h"
#include "sinav/eval/eval_report.h"
#include "sinav/io/progress_csv.h"
#include "sinav/io/run_dir.h"
#include "sinav/viz/plot.h"

namespace sinav {
namespace {

namespace fs = std::filesystem;

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string mean_ci(const std::vector<double>& values, int digits) {
  if (values.empty()) return "–";
  const SeedStats s = seed_stats(values);
  if (s.n < 2) return fixed(s.mean, digits);
  return fixed(s.mean, digits) + " ± " + fixed(s.ci95, digits);
}

// The cells of one (config, variant): group = config * V + variant, its seeds in plan order.
std::vector<SweepCell> group_cells(const SweepPlan& plan, size_t group) {
  std::vector<SweepCell> cells;
  const int64_t s = static_cast<int64_t>(plan.seeds.size());
  for (int64_t k = 0; k < s; ++k) cells.push_back(plan.cell(static_cast<int64_t>(group) * s + k));
  return cells;
}

// The evaluation rows: one per (config, variant, scenario) over its evaluated cells (each a
// seed: counts per 100 episodes, ratios and human return the seed's episode mean; ± the 95 %
// interval across seeds), then the robots without learning of each variant's world.
ReportTable evaluation_table(const SweepPlan& plan, const std::vector<SweepBaseline>& baselines) {
  ReportTable t;
  t.title = "Evaluation (" + std::to_string(plan.eval.episodes) + " episodes per scenario, seed " +
            std::to_string(plan.eval.seed) + ", deterministic policy)";
  t.header = {"config", "variant", "scenario", "seeds", "success", "collisions", "timeouts",
              "violations (entries)", "violation human-steps", "time ratio robot",
              "human return"};
  auto per100 = [](double count, int episodes) { return episodes > 0 ? 100.0 * count / episodes : 0.0; };
  struct Column {
    std::vector<double> success, collisions, timeouts, entries, steps, time_ratio, human_return;
    void add(const ScenarioMetrics& m, double (*per)(double, int)) {
      success.push_back(per(m.success, m.episodes));
      collisions.push_back(per(m.collisions, m.episodes));
      timeouts.push_back(per(m.timeouts, m.episodes));
      entries.push_back(per(static_cast<double>(m.proxemic_entries), m.episodes));
      steps.push_back(per(static_cast<double>(m.proxemic_violations), m.episodes));
      if (m.time_ratio_robot.count > 0) time_ratio.push_back(m.time_ratio_robot.mean);
      human_return.push_back(m.human_return.mean);
    }
    std::vector<std::string> cells(int seeds) const {
      return {std::to_string(seeds), mean_ci(success, 1),    mean_ci(collisions, 1),
              mean_ci(timeouts, 1),  mean_ci(entries, 0),    mean_ci(steps, 0),
              mean_ci(time_ratio, 3), mean_ci(human_return, 2)};
    }
  };
  for (size_t group = 0; group < plan.configs.size() * plan.variants.size(); ++group) {
    const std::string& config = plan.configs[group / plan.variants.size()];
    const std::string& variant = plan.variants[group % plan.variants.size()];
    std::vector<SweepCell> evaluated;
    for (const SweepCell& c : group_cells(plan, group)) {
      if (sweep_cell_state(plan, c) == SweepCellState::kDone) evaluated.push_back(c);
    }
    for (size_t s = 0; s < plan.eval.scenarios.size(); ++s) {
      Column col;
      int seeds = 0;
      for (const SweepCell& c : evaluated) {
        const std::string path = sweep_eval_path(c);
        const std::vector<ScenarioMetrics> all =
            scenario_metrics_from_json_array(read_file(path), path);
        if (s >= all.size()) continue;
        col.add(all[s], per100);
        ++seeds;
      }
      std::vector<std::string> row = {fs::path(config).stem().string(), variant,
                                      plan.eval.scenarios[s]};
      for (const std::string& cell : col.cells(seeds)) row.push_back(cell);
      t.rows.push_back(row);
    }
  }
  for (const SweepBaseline& b : baselines) {
    for (const ScenarioMetrics& m : b.metrics) {
      Column col;
      col.add(m, per100);
      std::vector<std::string> row = {b.policy + " (no learning)", b.variant, m.scenario};
      for (const std::string& cell : col.cells(1)) row.push_back(cell);
      t.rows.push_back(row);
    }
  }
  t.note = "Counts per 100 episodes. Violations (entries) count each intrusion into a personal "
           "space once and compare with the paper's Table II; human-steps count every step inside "
           "(SPEC §8). The robots without learning are evaluated in the world of each variant.";
  return t;
}

// The adaptation table: per (config, variant, family) the slope of the robot's clearance over the
// hidden r_prox, its r2, the clearance at the grid's ends and the entries per 100 humans passed,
// each across the evaluated cells' seeds; then the robots without learning.
ReportTable adaptation_table(const SweepPlan& plan, const std::vector<SweepBaseline>& baselines) {
  ReportTable t;
  t.title = "Adaptation benchmark (the robot's own clearance over the hidden r_prox)";
  t.header = {"config", "variant", "family", "seeds", "slope (m/m)", "r²",
              "clearance at the smallest r_prox (m)", "at the largest (m)",
              "entries per 100 humans passed", "collisions"};
  struct Column {
    std::vector<double> slope, r2, low, high, entries, collisions;
    void add(const AdaptationFamilyResult& f) {
      slope.push_back(f.fit.slope);
      r2.push_back(f.fit.r2);
      if (!f.bins.empty() && f.bins.front().humans > 0) low.push_back(f.bins.front().clearance);
      if (!f.bins.empty() && f.bins.back().humans > 0) high.push_back(f.bins.back().clearance);
      double n = 0.0, e = 0.0;
      for (const AdaptationBin& b : f.bins) {
        n += b.humans;
        e += b.entries;
      }
      entries.push_back(n > 0.0 ? 100.0 * e / n : 0.0);
      collisions.push_back(f.collisions);
    }
    std::vector<std::string> cells(int seeds) const {
      return {std::to_string(seeds), mean_ci(slope, 2), mean_ci(r2, 2), mean_ci(low, 2),
              mean_ci(high, 2), mean_ci(entries, 1), mean_ci(collisions, 1)};
    }
  };
  for (size_t group = 0; group < plan.configs.size() * plan.variants.size(); ++group) {
    const std::string& config = plan.configs[group / plan.variants.size()];
    const std::string& variant = plan.variants[group % plan.variants.size()];
    std::vector<AdaptationResult> seeds;
    for (const SweepCell& c : group_cells(plan, group)) {
      if (sweep_cell_state(plan, c) != SweepCellState::kDone) continue;
      const std::string path = RunDir{c.run_dir}.adaptation();
      seeds.push_back(adaptation_from_json(read_file(path), path));
    }
    if (seeds.empty()) continue;
    for (const AdaptationFamilyResult& first : seeds[0].families) {
      Column col;
      for (const AdaptationResult& r : seeds) {
        for (const AdaptationFamilyResult& f : r.families) {
          if (f.name == first.name) col.add(f);
        }
      }
      std::vector<std::string> row = {fs::path(config).stem().string(), variant, first.name};
      for (const std::string& cell : col.cells(static_cast<int>(seeds.size()))) row.push_back(cell);
      t.rows.push_back(row);
    }
  }
  for (const SweepBaseline& b : baselines) {
    for (const AdaptationFamilyResult& f : b.adaptation.families) {
      Column col;
      col.add(f);
      std::vector<std::string> row = {b.policy + " (no learning)", b.variant, f.name};
      for (const std::string& cell : col.cells(1)) row.push_back(cell);
      t.rows.push_back(row);
    }
  }
  t.note = "docs/adaptation.md: passing measures the robot's distance from its start-goal line "
           "when closest to each walking human, standing its closest distance from where the "
           "nearer standing human stood, circle_he its closest distance to every human it came "
           "within 1.5 m of (the humans' own keeping included). A fixed bubble has slope 0, a "
           "robot that keeps exactly each person's space 1.";
  return t;
}

}  // namespace

namespace {

// The training table: one row per (config, variant) over its trained cells, and every seed's
// success curve into *curves.
ReportTable training_table(const SweepPlan& plan, std::vector<Curve>* curves) {
  ReportTable table;
  table.title = "Results";
  table.header = {"config", "variant", "finished", "success (last 100)", "converged",
                  "steps to converge (M)", "env steps (M)", "train minutes"};
  std::vector<std::string> unfinished;  // partial, stale, damaged: named one by one
  int64_t pending = 0;
  for (size_t group = 0; group < plan.configs.size() * plan.variants.size(); ++group) {
    const std::string& config = plan.configs[group / plan.variants.size()];
    const std::string& variant = plan.variants[group % plan.variants.size()];
    std::vector<double> success, converge_steps, steps, minutes;
    int finished = 0, converged = 0, total = 0;
    for (const SweepCell& c : group_cells(plan, group)) {
      ++total;
      const ProgressColumns p = read_progress_csv(RunDir{c.run_dir}.progress_csv());
      if (!p.step.empty()) {
        curves->push_back({c.config_name + "/" + c.variant + " seed " + std::to_string(c.seed),
                           p.step, p.success_rate});
      }
      const SweepCellStatus status = sweep_cell_status(plan, c);
      if (status.state == SweepCellState::kPending) {
        ++pending;
        continue;
      }
      if (status.state != SweepCellState::kDone && status.state != SweepCellState::kTrained) {
        unfinished.push_back(std::to_string(c.index) + " (" + c.config_name + ", " + c.variant +
                             ", seed " + std::to_string(c.seed) + ", " +
                             sweep_cell_state_name(status.state) +
                             (status.why.empty() ? "" : ": " + status.why) + ")");
        continue;
      }
      ++finished;
      const RunSummary summary = read_run_summary(RunDir{c.run_dir}.summary());
      const ExperimentConfig cfg = sweep_cell_config(c);
      const bool has_criterion = cfg.train.converge_success_rate > 0.0;
      const double threshold = has_criterion ? cfg.train.converge_success_rate : 0.95;
      const int window = has_criterion ? cfg.train.converge_updates : 20;
      success.push_back(p.success_rate.empty() ? 0.0 : p.success_rate.back());
      steps.push_back((p.step.empty() ? 0.0 : p.step.back()) / 1e6);
      minutes.push_back(summary.wall_seconds_this_process / 60.0);
      const double at = converged_step(p, threshold, window);
      if (at >= 0.0) {
        ++converged;
        converge_steps.push_back(at / 1e6);
      }
    }
    table.rows.push_back({fs::path(config).stem().string(), variant,
                          std::to_string(finished) + "/" + std::to_string(total),
                          mean_ci(success, 3),
                          std::to_string(converged) + "/" + std::to_string(finished),
                          mean_ci(converge_steps, 2), mean_ci(steps, 2), mean_ci(minutes, 1)});
  }
  if (pending > 0) table.note = std::to_string(pending) + " cells not started.";
  if (!unfinished.empty()) {
    table.note += std::string(table.note.empty() ? "" : " ") +
                  "Unfinished, stale or damaged cells (not in the statistics):";
    for (const std::string& u : unfinished) table.note += " " + u + ";";
    table.note.back() = '.';
  }
  return table;
}

}  // namespace

ReportPage write_sweep_report(const SweepPlan& plan, const std::vector<SweepBaseline>& baselines) {
  ReportPage page;
  page.title = "sinav sweep: " + plan.name;
  page.intro =
      "Each row aggregates the seeds of one config and variant that have finished (summary.json "
      "written). ± is the 95 % confidence half-width across seeds (Student t). Success is the "
      "training success rate over the last 100 episodes of each run. A run converged when that "
      "rate held >= the threshold for the given number of updates in a row (the run's "
      "train.converge_* keys; 0.95 and 20 updates when its config sets none).";
  page.facts.push_back("Plan: " + plan.name + ", " + std::to_string(plan.num_cells()) +
                       " cells (" + std::to_string(plan.configs.size()) + " configs x " +
                       std::to_string(plan.variants.size()) + " variants x " +
                       std::to_string(plan.seeds.size()) + " seeds)");
  page.facts.push_back("Run directories: " + plan.out);
  std::vector<Curve> curves;
  page.tables.push_back(training_table(plan, &curves));
  if (plan.eval.enabled()) page.tables.push_back(evaluation_table(plan, baselines));
  if (plan.eval.enabled() && plan.eval.adaptation) {
    page.tables.push_back(adaptation_table(plan, baselines));
  }
  fs::create_directories(plan.out);
  if (!curves.empty()) {
    plot_curves(curves, "Training success rate per seed", "env steps",
                "success rate (last 100 episodes)", plan.out + "/success_curves.png");
    page.figures.push_back({"success_curves.png", "Training success rate of every run, per seed"});
  }
  write_file_atomic(plan.out + "/report.md", page_markdown(page));
  write_file_atomic(plan.out + "/report.html", page_html(page, plan.out));
  return page;
}

}  // namespace sinav
