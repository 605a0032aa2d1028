#include "status_line.h"

#include <unistd.h>

#include <iostream>

namespace sinav::cli {

StatusLine::StatusLine(bool quiet, double plain_seconds, double tty_seconds)
    : quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) != 0),
      plain_seconds_(plain_seconds),
      tty_seconds_(tty_seconds) {}

StatusLine::~StatusLine() { finish(); }

void StatusLine::show(const std::string& text, bool force) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (shown_ && !force && since < (tty_ ? tty_seconds_ : plain_seconds_)) return;
  last_ = now;
  shown_ = true;
  if (tty_) {
    std::cerr << "\r" << text << "\x1b[K" << std::flush;
    drawn_ = true;
  } else {
    std::cerr << text << "\n" << std::flush;
  }
}

void StatusLine::finish() {
  if (drawn_) std::cerr << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace sinav::cli
