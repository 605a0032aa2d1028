#include "sinav/report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sinav {
namespace {

// A table rendered both as Markdown and as HTML, so the two reports cannot disagree.
using Table = ReportTable;

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}
std::string fmt2(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), f, a, b);
  return buf;
}

// Two-sided 97.5% Student t quantiles for 1..30 degrees of freedom (then the normal 1.96).
double t975(int dof) {
  static const double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
                              2.228,  2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101,
                              2.093,  2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052,
                              2.048,  2.045, 2.042};
  if (dof < 1) return 0.0;
  return dof <= 30 ? kT[dof - 1] : 1.96;
}

// One cell of ours: a per-seed value list -> "m" (one seed) or "m ± ci" (several).
std::string seed_cell(const std::vector<double>& v, const char* f) {
  const SeedStats s = seed_stats(v);
  if (s.n == 0) return "–";
  if (s.n == 1) return s.mean == std::floor(s.mean) ? fmt("%.0f", s.mean) : fmt(f, s.mean);
  return fmt(f, s.mean) + " ± " + fmt(f, s.ci95);
}

// A ratio cell: with one seed the episodes' mean ± std; with several the seeds' mean ± 95% CI.
std::string ratio_cell(const std::vector<MeanStd>& per_seed) {
  std::vector<double> means;
  for (const MeanStd& m : per_seed) {
    if (m.count > 0) means.push_back(m.mean);
  }
  if (means.empty()) return "–";
  if (per_seed.size() == 1) return fmt2("%.2f ± %.2f", per_seed[0].mean, per_seed[0].std);
  return seed_cell(means, "%.2f");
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
  for (const char* s : {"circle_crossing_ho", "circle_crossing_he", "passing_prox",
                        "passing_noprox"}) {
    tables.push_back(scenario_table(r, s));
  }
  tables.push_back(training_table(r));
  return tables;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& data) {
  static const char* kChars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (uint8_t(data[i]) << 16) | (uint8_t(data[i + 1]) << 8) | uint8_t(data[i + 2]);
    for (int k = 3; k >= 0; --k) out += kChars[(v >> (6 * k)) & 63];
  }
  if (i < data.size()) {
    uint32_t v = uint8_t(data[i]) << 16;
    if (i + 1 < data.size()) v |= uint8_t(data[i + 1]) << 8;
    out += kChars[(v >> 18) & 63];
    out += kChars[(v >> 12) & 63];
    out += i + 1 < data.size() ? kChars[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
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

SeedStats seed_stats(const std::vector<double>& values) {
  SeedStats s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n > 1) {
    double sq = 0.0;
    for (double v : values) sq += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(sq / (s.n - 1));
    s.ci95 = t975(s.n - 1) * s.std / std::sqrt(double(s.n));
  }
  return s;
}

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

std::string page_markdown(const ReportPage& page) {
  std::ostringstream md;
  md << "# " << page.title << "\n\n";
  if (!page.intro.empty()) md << page.intro << "\n\n";
  for (const std::string& f : page.facts) md << "- " << f << "\n";
  if (!page.facts.empty()) md << "\n";
  for (const Table& t : page.tables) {
    md << "## " << t.title << "\n\n|";
    for (const std::string& h : t.header) md << " " << md_escape(h) << " |";
    md << "\n|";
    for (size_t k = 0; k < t.header.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& row : t.rows) {
      md << "|";
      for (const std::string& c : row) md << " " << md_escape(c) << " |";
      md << "\n";
    }
    if (!t.note.empty()) md << "\n" << t.note << "\n";
    md << "\n";
  }
  if (!page.figures.empty()) md << "## Figures\n\n";
  for (const ReportFigure& f : page.figures) {
    md << "![" << f.caption << "](" << f.path << ")\n\n*" << f.caption << "*\n\n";
  }
  return md.str();
}

std::string page_html(const ReportPage& page, const std::string& dir) {
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>" << html_escape(page.title)
    << "</title><style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em}"
       "table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid #bbb;"
       "padding:4px 8px;text-align:center}th{background:#eee}img{max-width:100%}"
       "figcaption{font-style:italic;color:#444}</style></head><body>";
  h << "<h1>" << html_escape(page.title) << "</h1>";
  if (!page.intro.empty()) h << "<p>" << html_escape(page.intro) << "</p>";
  if (!page.facts.empty()) {
    h << "<ul>";
    for (const std::string& f : page.facts) h << "<li>" << html_escape(f) << "</li>";
    h << "</ul>";
  }
  for (const Table& t : page.tables) {
    h << "<h2>" << html_escape(t.title) << "</h2><table><tr>";
    for (const std::string& c : t.header) h << "<th>" << html_escape(c) << "</th>";
    h << "</tr>";
    for (const auto& row : t.rows) {
      h << "<tr>";
      for (const std::string& c : row) h << "<td>" << html_escape(c) << "</td>";
      h << "</tr>";
    }
    h << "</table>";
    if (!t.note.empty()) h << "<p>" << html_escape(t.note) << "</p>";
  }
  if (!page.figures.empty()) h << "<h2>Figures</h2>";
  for (const ReportFigure& f : page.figures) {
    std::ifstream in(dir + "/" + f.path, std::ios::binary);
    std::ostringstream data;
    data << in.rdbuf();
    h << "<figure><img alt=\"" << html_escape(f.caption) << "\" src=\"data:image/png;base64,"
      << base64(data.str()) << "\"><figcaption>" << html_escape(f.caption)
      << "</figcaption></figure>";
  }
  h << "</body></html>\n";
  return h.str();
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
  page.figures = r.figures;
  return page;
}

}  // namespace

std::string report_markdown(const ReproduceReport& r) { return page_markdown(reproduce_page(r)); }

std::string report_html(const ReproduceReport& r, const std::string& dir) {
  return page_html(reproduce_page(r), dir);
}

}  // namespace sinav
