#include "sinav/io/progress_csv.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sinav {

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace

ProgressColumns read_progress_csv(const std::string& path) {
  ProgressColumns c;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return c;
  const std::vector<std::string> header = split_csv_line(line);
  // Each wanted column's place in the header (-1: absent).
  std::vector<std::pair<int, std::vector<double>*>> wanted;
  auto place = [&](const char* name, std::vector<double>* out) {
    const auto it = std::find(header.begin(), header.end(), name);
    wanted.emplace_back(it == header.end() ? -1 : static_cast<int>(it - header.begin()), out);
  };
#define SINAV_COLUMN(name) place(#name, &c.name);
  SINAV_PROGRESS_COLUMNS(SINAV_COLUMN)
#undef SINAV_COLUMN
  int last_col = 0;
  for (const auto& [col, out] : wanted) last_col = std::max(last_col, col);
  if (wanted[0].first < 0 || wanted[2].first < 0) return c;  // no step or success_rate
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (static_cast<int>(cells.size()) <= last_col) continue;  // torn tail
    try {
      for (const auto& [col, out] : wanted) {
        if (col >= 0) out->push_back(std::stod(cells[col]));
      }
    } catch (const std::exception&) {
      throw std::invalid_argument(path + ":" + std::to_string(line_no) + ": not a progress row");
    }
  }
  return c;
}

double converged_step(const ProgressColumns& p, double threshold, int updates) {
  int streak = 0;
  for (size_t i = 0; i < p.success_rate.size(); ++i) {
    streak = p.success_rate[i] >= threshold ? streak + 1 : 0;
    if (streak >= updates) return p.step[i];
  }
  return -1.0;
}

}  // namespace sinav
