#include "sinav/io/run_watch.h"

#include <algorithm>
#include <cstdio>

#include "sinav/io/progress_csv.h"
#include "sinav/io/run_dir.h"

namespace sinav {

std::string short_count(double n) {
  char buf[32];
  if (n >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.2fM", n / 1e6);
  } else if (n >= 1e3) {
    std::snprintf(buf, sizeof buf, "%.0fk", n / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f", n);
  }
  return buf;
}

std::string short_duration(double s) {
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ds", static_cast<int>(s));
  }
  return buf;
}

void RunWatch::add(const std::string& label, const std::string& run_dir, int64_t total_steps) {
  Run r;
  r.dir = run_dir;
  r.total = total_steps;
  runs_[label] = r;
}

void RunWatch::remove(const std::string& label) { runs_.erase(label); }

std::string RunWatch::line() {
  std::string out;
  const auto now = std::chrono::steady_clock::now();
  for (auto& [label, r] : runs_) {
    ProgressColumns p;
    try {
      p = read_progress_csv(RunDir{r.dir}.progress_csv());
    } catch (const std::exception&) {
      // A row being written; the next reading has it whole.
    }
    out += out.empty() ? "" : " | ";
    out += label + " ";
    if (p.rows() == 0) {
      out += "starting";
      continue;
    }
    const double step = p.step.back();
    if (r.last_step >= 0.0 && step > r.last_step) {
      const double dt = std::chrono::duration<double>(now - r.last_time).count();
      if (dt > 0.0) r.rate = (step - r.last_step) / dt;
    }
    if (step != r.last_step) {
      r.last_step = step;
      r.last_time = now;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s/%s", short_count(step).c_str(),
                  short_count(static_cast<double>(r.total)).c_str());
    out += buf;
    if (r.rate > 0.0) {
      out += " " + short_count(r.rate) + "/s ETA " +
             short_duration(std::max(0.0, (static_cast<double>(r.total) - step) / r.rate));
    }
    std::snprintf(buf, sizeof buf, " success %.2f", p.success_rate.back());
    out += buf;
  }
  return out;
}

}  // namespace sinav
