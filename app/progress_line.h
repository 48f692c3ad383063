#pragma once
// Progress of long work on stderr, with the time it took so far and an estimate of the time left:
//   [train] runs 12 / 40, 0:18 elapsed, about 0:42 left
// rewritten in place on a terminal, one line per step otherwise (a log file, a batch job's
// output). The estimate assumes that what is left takes as long per item as what is done.

#include <chrono>
#include <cstddef>
#include <string>

namespace faultbench::app {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label);

  // `done` of `total` `what` ("runs", "models"), and what was finished last, if anything. Done 0,
  // or another `what`, starts a stage: its clock starts there.
  void update(const std::string& what, std::size_t done, std::size_t total,
              const std::string& last = "");

 private:
  std::string label_;
  std::string what_;
  bool tty_ = false;
  bool line_open_ = false;  // a line rewritten in place, not ended yet
  std::chrono::steady_clock::time_point start_;
};

// m:ss, or h:mm:ss from an hour on.
std::string clock_text(double seconds);

}  // namespace faultbench::app
