// Wall time of a stretch of work, for the figures the reports and benchmarks print.
#pragma once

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

}  // namespace brdf::util
