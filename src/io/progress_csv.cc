#include "sinav/io/progress_csv.h"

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
  int step_col = -1, success_col = -1;
  for (size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "step") step_col = static_cast<int>(k);
    if (header[k] == "success_rate") success_col = static_cast<int>(k);
  }
  if (step_col < 0 || success_col < 0) return c;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (static_cast<int>(cells.size()) <= std::max(step_col, success_col)) continue;  // torn tail
    try {
      c.step.push_back(std::stod(cells[step_col]));
      c.success_rate.push_back(std::stod(cells[success_col]));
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
