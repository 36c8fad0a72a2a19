// Wall and CPU time of a stretch of work, for the figures the reports and benchmarks print.
#pragma once

#include <time.h>

#include <chrono>

namespace brdf::util {

/// Starts on construction; seconds() is the wall time since then (or since restart()).
class Stopwatch {
 public:
  Stopwatch() : t0_(Clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  void restart() { t0_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point t0_;
};

/// CPU time of the calling thread: what work on a busy machine costs, without the time it
/// waited for a core.
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace brdf::util
