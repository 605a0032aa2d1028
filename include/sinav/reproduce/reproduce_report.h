// The report of `sinav reproduce`: the paper's Table II with our numbers beside the paper's,
// statistics across seeds, training curves and the Fig. 6-style figures, as Markdown and as one
// self-contained HTML page (a page of report/report.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sinav/eval/adaptation.h"
#include "sinav/eval/metrics.h"
#include "sinav/report/report.h"
#include "sinav/viz/plot.h"

namespace sinav {

// One method (socially integrated, socially aware k=0, k=15) over its seeds.
struct MethodResults {
  std::string key;    // si | sa_k0 | sa_k15
  std::string label;  // "Ours (SI)", "SA (k=0)", "SA (k=15)"
  std::vector<std::string> run_dirs;                          // one per seed
  std::vector<std::map<std::string, ScenarioMetrics>> seeds;  // per seed: scenario -> metrics
  std::vector<double> train_seconds;                          // per seed, wall time of training
  std::vector<double> final_success_rate;                     // per seed, last progress row
  std::vector<AdaptationResult> adaptation;                   // per seed, the benchmark
  bool learned = true;  // false for the robots without learning (straight, orca): no training
};

struct ReproduceReport {
  std::string budget;       // quick | paper
  long long steps_per_run = 0;
  int episodes = 0;         // evaluation episodes per scenario
  std::string command;      // the command that produced it
  std::string machine;      // e.g. "2 cores, Debian 12"
  std::string world;        // one line: the world the runs were trained and evaluated in
  std::vector<std::string> deviations;  // from the paper's Table I, one sentence each
  std::vector<MethodResults> methods;  // the learned methods, then the baselines
  std::vector<ReportTable> extra_tables;  // after Table II: the recorded pedestrians
  std::vector<ReportFigure> figures;
};

// The paper's Table II entry for (scenario "HO"/"HE", method key), if there is one.
struct PaperRow {
  int collisions, timeouts, violations;
  double dist_robot, dist_robot_std, dist_human, dist_human_std;
  double time_robot, time_robot_std, time_human, time_human_std;
  double human_return, human_return_std;
};
const PaperRow* paper_table2(const std::string& scenario_short, const std::string& method_key);

// A row of the recorded-pedestrians table: `robot` on `scene` with the model of each seed (one
// for a robot without learning): success, collisions, of them with newcomers and on appearance,
// timeouts, proxemic entries, closest approach and the robot's time ratio. One model: its counts
// and the time ratio's mean ± std over the episodes; several: each cell's mean ± the 95 %
// confidence half-width across the seeds (seed_cell, ratio_cell).
std::vector<std::string> recorded_table_row(const std::string& robot, const std::string& scene,
                                            const std::vector<ScenarioMetrics>& seeds);

// The adaptation benchmark of every method (eval/adaptation.h): per family its slope of clearance
// over r_prox (one seed: the fit's; several: the mean ± the 95 % half-width across seeds), r2,
// the mean clearance at each grid value and the entries per grid value.
ReportTable adaptation_table(const std::vector<MethodResults>& methods);
// The clearance of `family` at each grid value, one curve per method (its seeds' mean): the
// quantitative Fig. 6. Methods without that family are left out.
std::vector<Curve> adaptation_curves(const std::vector<MethodResults>& methods,
                                     const std::string& family);

std::string report_markdown(const ReproduceReport& report);
// The same content; images are embedded (base64) so the page stands alone.
std::string report_html(const ReproduceReport& report, const std::string& report_dir);

}  // namespace sinav
