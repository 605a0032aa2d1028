#include "sinav/report/report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sinav {
namespace {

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

// One cell: a per-seed value list -> "m" (one seed) or "m ± ci" (several).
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

}  // namespace sinav
