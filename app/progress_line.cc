#include "app/progress_line.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace faultbench::app {

ProgressLine::ProgressLine(std::string label)
    : label_(std::move(label)),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::update(const std::string& what, std::size_t done, std::size_t total,
                          const std::string& last) {
  const auto now = std::chrono::steady_clock::now();
  if (done == 0 || what != what_) {
    if (line_open_) std::fprintf(stderr, "\n");
    line_open_ = false;
    what_ = what;
    start_ = now;
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::string text =
      "[" + label_ + "] " + what + " " + std::to_string(done) + " / " + std::to_string(total);
  if (!last.empty()) text += " (" + last + ")";
  if (done > 0) text += ", " + clock_text(elapsed) + " elapsed";
  if (done > 0 && done < total) {
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    text += ", about " + clock_text(left) + " left";
  }
  if (tty_) {
    // Cleared to the end of the line: the text before it may have been longer.
    std::fprintf(stderr, "\r%s\033[K", text.c_str());
    line_open_ = done < total;
    if (!line_open_) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace faultbench::app
