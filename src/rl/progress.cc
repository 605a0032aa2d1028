#include "sinav/rl/progress.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sinav/base/files.h"

namespace sinav::rl {

const char* const kProgressColumns =
    "step,episodes,success_rate,collision_rate,timeout_rate,ep_return_mean,ep_length_mean,fps,"
    "policy_loss,value_loss,entropy,approx_kl,clip_fraction,explained_variance";

std::string format_progress_row(const ProgressRow& r) {
  char buf[512];
  std::snprintf(
      buf, sizeof(buf), "%lld,%lld,%.4f,%.4f,%.4f,%.5g,%.5g,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g",
      static_cast<long long>(r.step), static_cast<long long>(r.episodes), r.success_rate,
      r.collision_rate, r.timeout_rate, r.ep_return_mean, r.ep_length_mean, r.fps, r.policy_loss,
      r.value_loss, r.entropy, r.approx_kl, r.clip_fraction, r.explained_variance);
  return buf;
}

void EpisodeWindow::add(const Episode& e) {
  episodes_.push_back(e);
  while (episodes_.size() > capacity_) episodes_.pop_front();
}

void EpisodeWindow::fill(ProgressRow* row) const {
  const double n = static_cast<double>(episodes_.size());
  row->success_rate = row->collision_rate = row->timeout_rate = 0.0;
  row->ep_return_mean = row->ep_length_mean = 0.0;
  if (episodes_.empty()) return;
  for (const Episode& e : episodes_) {
    row->success_rate += e.end == EpisodeEnd::kSuccess;
    row->collision_rate += e.end == EpisodeEnd::kCollision;
    row->timeout_rate += e.end == EpisodeEnd::kTimeout;
    row->ep_return_mean += e.ep_return;
    row->ep_length_mean += e.length;
  }
  row->success_rate /= n;
  row->collision_rate /= n;
  row->timeout_rate /= n;
  row->ep_return_mean /= n;
  row->ep_length_mean /= n;
}

void truncate_progress_csv(const std::string& path, int64_t max_step) {
  std::ostringstream out;
  out << kProgressColumns << "\n";
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (in && std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    if (line.empty()) continue;
    char* end = nullptr;
    const long long step = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != ',') continue;  // a torn last line from a kill
    if (step <= max_step) out << line << "\n";
  }
  write_file_atomic(path, out.str());
}

void append_line(const std::string& path, const std::string& line) {
  std::ofstream out(path, std::ios::app);
  out << line << "\n";
  out.flush();
  if (!out) throw std::runtime_error("cannot append to " + path);
}

namespace {
std::string human(double v) {
  char buf[32];
  if (v >= 1e6)
    std::snprintf(buf, sizeof(buf), "%.2fM", v / 1e6);
  else if (v >= 1e3)
    std::snprintf(buf, sizeof(buf), "%.1fk", v / 1e3);
  else
    std::snprintf(buf, sizeof(buf), "%.0f", v);
  return buf;
}
}  // namespace

std::string progress_bar_line(const ProgressRow& row, int64_t total_steps, double elapsed_s,
                              int64_t start_step) {
  const double frac = total_steps > 0 ? std::min(1.0, double(row.step) / double(total_steps)) : 1.0;
  const int width = 24, filled = static_cast<int>(frac * width + 0.5);
  std::string bar(filled, '#');
  bar += std::string(width - filled, '.');
  const double done = static_cast<double>(row.step - start_step);
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
  const double eta = rate > 0 ? (total_steps - row.step) / rate : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "[%s] %5.1f%%  %s/%s steps  %s steps/s  success %.2f  collision %.2f  ETA "
                "%dm%02ds",
                bar.c_str(), 100.0 * frac, human(double(row.step)).c_str(),
                human(double(total_steps)).c_str(), human(rate).c_str(), row.success_rate,
                row.collision_rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  if (row.aux_loss > 0.0) {
    char aux[48];
    std::snprintf(aux, sizeof(aux), "  aux r_prox mse %.4f", row.aux_loss);
    return std::string(buf) + aux;
  }
  return buf;
}

}  // namespace sinav::rl
