// The progress line of `brdfsim tradeoff`: which steps are running, how many are done, and an
// ETA. Sweeps and tool runs go on at once on several threads, so one object, behind a mutex,
// prints one line per event on stderr.
//
// ETA: each step has a weight (its expected seconds: a sweep by its vector count, a Yosys or
// nextpnr run a fixed figure); the wall time so far divided by the weight done gives the rate,
// which times the weight left gives the ETA. A step answered from the cache takes its weight
// out of the sum instead, so a mostly cached run does not predict from its cache reads.
#pragma once

#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "sim/util/timer.hpp"

namespace brdf::sim::tradeoff {

class Progress {
 public:
  /// `label` heads every line ("tradeoff", "design").
  explicit Progress(bool print, std::string label = "tradeoff")
      : print_(print), label_(std::move(label)) {}
  /// Announces a step before the run starts; `weight` in expected seconds.
  void add(const std::string& what, double weight);
  void started(const std::string& what);
  void finished(const std::string& what, bool cached);

 private:
  /// "12/86 steps, 3:10, ETA 6:20" (the line's head); m_ held.
  std::string status() const;
  void print(const std::string& event);
  mutable std::mutex m_;
  bool print_;
  std::string label_;
  util::Stopwatch clock_;
  std::map<std::string, double> weight_;
  std::set<std::string> running_, finished_;
  double total_ = 0, done_ = 0;
  std::size_t steps_done_ = 0;
};

/// "m:ss" or "h:mm:ss".
std::string clock_text(double seconds);

}  // namespace brdf::sim::tradeoff
