// The report of `sinav reproduce`: the paper's Table II beside ours, the per-scenario tables and
// the training table, on a page of the report library (report/report.h).
#include "sinav/reproduce/reproduce_report.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sinav/reproduce/reproduce.h"

namespace sinav {
namespace {

using Table = ReportTable;

std::string fmt2(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), f, a, b);
  return buf;
}

template <typename F>
std::vector<double> per_seed(const MethodResults& m, const std::string& scenario, F f) {
  std::vector<double> v;
  for (const auto& seed : m.seeds) {
    auto it = seed.find(scenario);
    if (it != seed.end()) v.push_back(f(it->second));
  }
  return v;
}

std::vector<MeanStd> per_seed_ms(const MethodResults& m, const std::string& scenario,
                                 MeanStd ScenarioMetrics::*field) {
  std::vector<MeanStd> v;
  for (const auto& seed : m.seeds) {
    auto it = seed.find(scenario);
    if (it != seed.end()) v.push_back(it->second.*field);
  }
  return v;
}

std::string paper_ms(double m, double s) { return fmt2("%.2f ± %.2f", m, s); }

Table table2(const ReproduceReport& r) {
  Table t;
  t.title = "Table II — circle crossing, " + std::to_string(r.episodes) +
            " episodes per scenario (ours | paper)";
  // The paper does not say how it counts violations; its figures are of the size of our entry
  // counts (SPEC §8), so the entries stand beside the paper's and the human-steps follow.
  t.header = {"Scenario", "Method", "Col.", "Timeout", "# Proxemic violations (entries)",
              "Violation human-steps", "Distance ratio robot", "Distance ratio human",
              "Time ratio robot", "Time ratio human", "Human return"};
  const std::pair<const char*, const char*> scenarios[] = {{"HO", "circle_crossing_ho"},
                                                           {"HE", "circle_crossing_he"}};
  for (const auto& [short_name, scenario] : scenarios) {
    for (const MethodResults& m : r.methods) {
      const PaperRow* p = paper_table2(short_name, m.key);
      auto both = [&](const std::string& ours, const std::string& paper) {
        return ours + " | " + (p ? paper : "–");
      };
      std::vector<std::string> row = {short_name, m.label};
      row.push_back(both(seed_cell(per_seed(m, scenario, [](const ScenarioMetrics& s) {
                                     return double(s.collisions);
                                   }), "%.1f"),
                         p ? std::to_string(p->collisions) : ""));
      row.push_back(both(seed_cell(per_seed(m, scenario, [](const ScenarioMetrics& s) {
                                     return double(s.timeouts);
                                   }), "%.1f"),
                         p ? std::to_string(p->timeouts) : ""));
      row.push_back(both(seed_cell(per_seed(m, scenario, [](const ScenarioMetrics& s) {
                                     return double(s.proxemic_entries);
                                   }), "%.0f"),
                         p ? std::to_string(p->violations) : ""));
      row.push_back(seed_cell(per_seed(m, scenario, [](const ScenarioMetrics& s) {
                                return double(s.proxemic_violations);
                              }), "%.0f"));
      row.push_back(both(ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::distance_ratio_robot)),
                         p ? paper_ms(p->dist_robot, p->dist_robot_std) : ""));
      row.push_back(both(ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::distance_ratio_human)),
                         p ? paper_ms(p->dist_human, p->dist_human_std) : ""));
      row.push_back(both(ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::time_ratio_robot)),
                         p ? paper_ms(p->time_robot, p->time_robot_std) : ""));
      row.push_back(both(ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::time_ratio_human)),
                         p ? paper_ms(p->time_human, p->time_human_std) : ""));
      row.push_back(both(ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::human_return)),
                         p ? paper_ms(p->human_return, p->human_return_std) : ""));
      t.rows.push_back(row);
    }
  }
  const int seeds = r.methods.empty() ? 0 : static_cast<int>(r.methods[0].seeds.size());
  t.note = seeds > 1
               ? "Ours: mean over " + std::to_string(seeds) +
                     " seeds ± the 95% confidence half-width (Student t) across seeds; ratios and "
                     "human return are first averaged over the episodes of each seed."
               : "Ours: one seed; ratios and human return as mean ± std over episodes (counts are "
                 "totals over the episodes).";
  return t;
}

Table scenario_table(const ReproduceReport& r, const std::string& scenario) {
  Table t;
  t.title = "Scenario " + scenario;
  t.header = {"Method", "Success", "Col.", "Timeout", "# Proxemic violations (entries)",
              "Violation human-steps", "Distance ratio robot", "Time ratio robot", "Human return",
              "Human-human col. / viol."};
  for (const MethodResults& m : r.methods) {
    auto count = [&](int ScenarioMetrics::*f) {
      return seed_cell(per_seed(m, scenario, [f](const ScenarioMetrics& s) { return double(s.*f); }),
                       "%.1f");
    };
    const std::vector<double> hh_c = per_seed(
        m, scenario, [](const ScenarioMetrics& s) { return double(s.human_human_collisions); });
    const std::vector<double> hh_v = per_seed(
        m, scenario, [](const ScenarioMetrics& s) { return double(s.human_human_violations); });
    t.rows.push_back(
        {m.label, count(&ScenarioMetrics::success), count(&ScenarioMetrics::collisions),
         count(&ScenarioMetrics::timeouts),
         seed_cell(per_seed(m, scenario,
                            [](const ScenarioMetrics& s) { return double(s.proxemic_entries); }),
                   "%.0f"),
         seed_cell(per_seed(m, scenario,
                            [](const ScenarioMetrics& s) { return double(s.proxemic_violations); }),
                   "%.0f"),
         ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::distance_ratio_robot)),
         ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::time_ratio_robot)),
         ratio_cell(per_seed_ms(m, scenario, &ScenarioMetrics::human_return)),
         seed_cell(hh_c, "%.0f") + " / " + seed_cell(hh_v, "%.0f")});
  }
  return t;
}

Table training_table(const ReproduceReport& r) {
  Table t;
  t.title = "Training";
  t.header = {"Method", "Seeds", "Steps per run", "Final training success rate",
              "Wall time per run (s)", "Run directories"};
  for (const MethodResults& m : r.methods) {
    if (!m.learned) continue;
    std::string dirs;
    for (const std::string& d : m.run_dirs) dirs += (dirs.empty() ? "" : ", ") + d;
    t.rows.push_back({m.label, std::to_string(m.seeds.size()), std::to_string(r.steps_per_run),
                      seed_cell(m.final_success_rate, "%.3f"), seed_cell(m.train_seconds, "%.0f"),
                      dirs});
  }
  return t;
}

std::vector<Table> all_tables(const ReproduceReport& r) {
  std::vector<Table> tables = {table2(r)};
  for (const std::string& s : reproduce_scenarios()) {
    tables.push_back(scenario_table(r, s));
  }
  tables.push_back(training_table(r));
  return tables;
}

// The opening paragraph: what was reproduced, in which world, and how it departs from Table I.
std::string intro(const ReproduceReport& r) {
  std::string s =
      "Reproduction of Flögel et al., \"Socially Integrated Navigation: A Social Acting Robot "
      "with Deep Reinforcement Learning\" (IROS 2024) with sinav. Cells read *ours | paper*; the "
      "robots without learning (straight, orca) are the floor a learned policy must beat.";
  if (!r.world.empty()) s += " World: " + r.world + ".";
  if (!r.deviations.empty()) {
    s += " Deviations from the paper's Table I:";
    for (const std::string& d : r.deviations) s += " " + d;
  }
  return s;
}

}  // namespace

const PaperRow* paper_table2(const std::string& scenario, const std::string& method) {
  // SPEC §8 (the paper's Table II).
  static const PaperRow kHoSa0{2, 3, 177, 1.24, 0.24, 1.03, 0.04, 1.06, 0.23, 1.10, 0.13, -1.50, 2.36};
  static const PaperRow kHoSa15{1, 0, 554, 1.11, 0.06, 1.03, 0.06, 1.05, 0.14, 1.12, 0.16, -1.76, 3.59};
  static const PaperRow kHoSi{0, 0, 41, 1.14, 0.04, 1.03, 0.03, 1.00, 0.11, 1.10, 0.13, -1.29, 1.24};
  static const PaperRow kHeSa0{2, 2, 197, 1.25, 0.27, 1.03, 0.03, 1.08, 0.22, 1.10, 0.11, -1.63, 2.06};
  static const PaperRow kHeSa15{2, 0, 632, 1.11, 0.05, 1.03, 0.03, 1.05, 0.10, 1.10, 0.11, -1.93, 3.34};
  static const PaperRow kHeSi{0, 0, 34, 1.14, 0.03, 1.02, 0.03, 1.01, 0.09, 1.10, 0.10, -1.38, 1.04};
  if (scenario == "HO") {
    if (method == "sa_k0") return &kHoSa0;
    if (method == "sa_k15") return &kHoSa15;
    if (method == "si") return &kHoSi;
  } else if (scenario == "HE") {
    if (method == "sa_k0") return &kHeSa0;
    if (method == "sa_k15") return &kHeSa15;
    if (method == "si") return &kHeSi;
  }
  return nullptr;
}

namespace {

ReportPage reproduce_page(const ReproduceReport& r) {
  ReportPage page;
  page.title = "sinav reproduction report";
  page.intro = intro(r);
  page.facts = {"Budget: " + r.budget + ", " + std::to_string(r.steps_per_run) +
                    " env steps per training run",
                "Evaluation: " + std::to_string(r.episodes) + " fixed-seed episodes per scenario",
                "Command: `" + r.command + "`", "Machine: " + r.machine};
  page.tables = all_tables(r);
  page.tables.insert(page.tables.end(), r.extra_tables.begin(), r.extra_tables.end());
  page.figures = r.figures;
  return page;
}

}  // namespace

std::vector<std::string> recorded_table_row(const std::string& robot, const std::string& scene,
                                            const std::vector<ScenarioMetrics>& seeds) {
  std::vector<std::string> row{robot, scene};
  auto counts = [&](auto member) {
    std::vector<double> v;
    for (const ScenarioMetrics& m : seeds) v.push_back(static_cast<double>(m.*member));
    row.push_back(seed_cell(v, "%.1f"));
  };
  counts(&ScenarioMetrics::success);
  counts(&ScenarioMetrics::collisions);
  counts(&ScenarioMetrics::collisions_with_newcomers);
  counts(&ScenarioMetrics::collisions_on_appearance);
  counts(&ScenarioMetrics::timeouts);
  counts(&ScenarioMetrics::proxemic_entries);
  std::vector<double> closest;
  std::vector<MeanStd> time_ratio;
  for (const ScenarioMetrics& m : seeds) {
    closest.push_back(m.closest_approach.mean);
    time_ratio.push_back(m.time_ratio_robot);
  }
  row.push_back(seed_cell(closest, "%.2f"));
  row.push_back(ratio_cell(time_ratio));
  return row;
}

std::string report_markdown(const ReproduceReport& r) { return page_markdown(reproduce_page(r)); }

std::string report_html(const ReproduceReport& r, const std::string& dir) {
  return page_html(reproduce_page(r), dir);
}

// The family `name` of one seed's benchmark, or nullptr.
const AdaptationFamilyResult* find_family(const AdaptationResult& r, const std::string& name) {
  for (const AdaptationFamilyResult& f : r.families) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

ReportTable adaptation_table(const std::vector<MethodResults>& methods) {
  Table t;
  t.title = "Adaptation: the robot's own clearance over the humans' hidden r_prox";
  std::vector<double> grid;
  for (const MethodResults& m : methods) {
    if (!m.adaptation.empty() && !m.adaptation[0].families.empty()) {
      for (const AdaptationBin& b : m.adaptation[0].families[0].bins) grid.push_back(b.r_prox);
      break;
    }
  }
  t.header = {"Method", "Family", "Measure", "Slope (m/m)", "r²", "Collisions"};
  for (double r : grid) t.header.push_back(fmt2("at %.1f m", r, 0.0));
  t.header.push_back("Entries per r_prox");
  for (const MethodResults& m : methods) {
    if (m.adaptation.empty()) continue;
    for (const AdaptationFamilyResult& first : m.adaptation[0].families) {
      std::vector<double> slope, r2, collisions;
      std::vector<std::vector<double>> clearance(grid.size()), entries(grid.size());
      for (const AdaptationResult& seed : m.adaptation) {
        const AdaptationFamilyResult* f = find_family(seed, first.name);
        if (f == nullptr) continue;
        slope.push_back(f->fit.slope);
        r2.push_back(f->fit.r2);
        collisions.push_back(f->collisions);
        for (size_t k = 0; k < grid.size() && k < f->bins.size(); ++k) {
          if (f->bins[k].humans > 0) clearance[k].push_back(f->bins[k].clearance);
          entries[k].push_back(f->bins[k].entries);
        }
      }
      std::vector<std::string> row = {m.label,
                                      first.name,
                                      clearance_measure_names().name(first.measure),
                                      seed_cell(slope, "%+.2f"),
                                      seed_cell(r2, "%.2f"),
                                      seed_cell(collisions, "%.1f")};
      for (const std::vector<double>& c : clearance) row.push_back(seed_cell(c, "%.2f"));
      std::string e;
      for (const std::vector<double>& v : entries) {
        e += (e.empty() ? "" : " / ") + fmt2("%.1f", seed_stats(v).mean, 0.0);
      }
      row.push_back(e);
      t.rows.push_back(row);
    }
  }
  t.note =
      "Scenes that differ only in the humans' hidden r_prox (docs/adaptation.md): `passing` "
      "(passing_prox's walking pair, every pair of r_prox values of the grid; the robot's "
      "distance from its start-goal line when closest to each of them: what the robot did, the "
      "humans giving way themselves), `standing` (standing_prox's pair; the robot's smallest "
      "surface distance from where the nearer one stood), `circle_he` (the HE circle crossing; "
      "its closest surface distance to every human it came within 1.5 m of, which also holds the "
      "humans' own keeping). Slope: least squares of the clearance over r_prox; a robot that "
      "keeps one bubble from everybody has 0, one that keeps exactly each person's space 1. "
      "With several seeds, the mean ± the 95 % half-width across them. Entries: into that "
      "r_prox's spaces, per seed.";
  return t;
}

std::vector<Curve> adaptation_curves(const std::vector<MethodResults>& methods,
                                     const std::string& family) {
  std::vector<Curve> curves;
  for (const MethodResults& m : methods) {
    Curve c;
    c.label = m.label;
    std::vector<std::vector<double>> at;
    for (const AdaptationResult& seed : m.adaptation) {
      const AdaptationFamilyResult* f = find_family(seed, family);
      if (f == nullptr) continue;
      if (c.xs.empty()) {
        for (const AdaptationBin& b : f->bins) c.xs.push_back(b.r_prox);
        at.resize(f->bins.size());
      }
      for (size_t k = 0; k < at.size() && k < f->bins.size(); ++k) {
        if (f->bins[k].humans > 0) at[k].push_back(f->bins[k].clearance);
      }
    }
    if (c.xs.empty()) continue;
    for (const std::vector<double>& v : at) {
      c.ys.push_back(v.empty() ? std::nan("") : seed_stats(v).mean);
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace sinav
