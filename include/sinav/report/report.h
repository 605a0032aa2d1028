// Report pages: tables, facts and figures as Markdown and as one self-contained HTML page, and the
// statistics across seeds they show. `sinav reproduce`'s report (reproduce/reproduce_report.h)
// and `sinav sweep --report` (report/sweep_report.h) are such pages.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sinav/eval/metrics.h"

namespace sinav {

// A figure made for the report (paths relative to the report's directory).
struct ReportFigure {
  std::string path;
  std::string caption;
};

// A page of the report library's style (Markdown, or one self-contained HTML file with the
// figures embedded): `sinav reproduce`'s report and `sinav sweep --report` are both such pages.
struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string note;
};
struct ReportPage {
  std::string title;
  std::string intro;               // one paragraph
  std::vector<std::string> facts;  // bullet lines (command, machine, ...)
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;  // PNG paths relative to the page's directory
};
std::string page_markdown(const ReportPage& page);
std::string page_html(const ReportPage& page, const std::string& dir);

// Mean, sample standard deviation and the 95% confidence half-width (Student t) of values.
struct SeedStats {
  double mean = 0.0, std = 0.0, ci95 = 0.0;
  int n = 0;
};
SeedStats seed_stats(const std::vector<double>& values);

// A cell of per-seed values: "m" for one seed, "m ± ci95" for several (`format` for each
// number), "–" for none.
std::string seed_cell(const std::vector<double>& values, const char* format);
// A ratio cell: with one seed the episodes' mean ± std; with several the seeds' mean ± 95 % CI.
std::string ratio_cell(const std::vector<MeanStd>& per_seed);

}  // namespace sinav
