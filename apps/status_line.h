// The status line of a long command (train, reproduce, sweep, eval, calibrate): on a terminal one
// line redrawn in place, at most every `tty_seconds`; otherwise (a log file, a scheduler) a plain
// line every `plain_seconds`; nothing with --quiet. Written to stderr, so stdout stays the result.
#pragma once

#include <chrono>
#include <string>

namespace sinav::cli {

class StatusLine {
 public:
  explicit StatusLine(bool quiet, double plain_seconds = 30.0, double tty_seconds = 0.25);
  ~StatusLine();  // ends a redrawn line
  // Shows `text` if the interval has passed (or `force`).
  void show(const std::string& text, bool force = false);
  // Ends a redrawn line, so that what is printed next starts on a line of its own.
  void finish();
  bool quiet() const { return quiet_; }

 private:
  bool quiet_, tty_, drawn_ = false;
  double plain_seconds_, tty_seconds_;
  std::chrono::steady_clock::time_point last_;
  bool shown_ = false;
};

}  // namespace sinav::cli
