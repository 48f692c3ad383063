#pragma once
// The time a piece of work took, as the calling thread's CPU time (what the work cost, whatever
// else the machine runs) and as wall time (what a real-time caller waited, load included).

#include <chrono>
#include <ctime>

namespace faultbench::base {

struct CpuWallSeconds {
  double cpu = 0.0;   // s of this thread's CPU time (CLOCK_THREAD_CPUTIME_ID)
  double wall = 0.0;  // s of steady-clock time
};

class Stopwatch {
 public:
  Stopwatch() : cpu_start_(thread_cpu_seconds()), wall_start_(std::chrono::steady_clock::now()) {}

  CpuWallSeconds elapsed() const {
    return {thread_cpu_seconds() - cpu_start_,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count()};
  }

  static double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
  }

 private:
  double cpu_start_;
  std::chrono::steady_clock::time_point wall_start_;
};

// Seconds of steady-clock time since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace faultbench::base
