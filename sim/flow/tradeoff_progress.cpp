#include "sim/flow/tradeoff_progress.hpp"

#include <iostream>

namespace brdf::sim::tradeoff {

std::string clock_text(double seconds) {
  const long s = seconds < 0 ? 0 : static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

void Progress::add(const std::string& what, double weight) {
  const std::lock_guard<std::mutex> lock(m_);
  weight_[what] = weight;
  total_ += weight;
}

void Progress::started(const std::string& what) {
  const std::lock_guard<std::mutex> lock(m_);
  running_.insert(what);
  print("start " + what);
}

void Progress::finished(const std::string& what, bool cached) {
  const std::lock_guard<std::mutex> lock(m_);
  running_.erase(what);
  if (!finished_.insert(what).second)
    return print((cached ? "cached " : "done ") + what);  // a retry
  const double w = weight_.count(what) ? weight_[what] : 0.0;
  if (cached) {
    total_ -= w;  // costs nothing: no longer part of the estimate
  } else {
    done_ += w;
  }
  ++steps_done_;
  print((cached ? "cached " : "done ") + what);
}

std::string Progress::status() const {
  const double t = clock_.seconds();
  std::string s = std::to_string(steps_done_) + "/" + std::to_string(weight_.size()) + " steps, " +
                  clock_text(t);
  if (done_ > 0 && total_ > done_) s += ", ETA " + clock_text(t * (total_ - done_) / done_);
  return s;
}

void Progress::print(const std::string& event) {
  if (!print_) return;
  std::string line = label_ + ": [" + status() + "] " + event;
  if (!running_.empty()) {
    line += "; running:";
    for (const auto& r : running_) line += " " + r + ",";
    line.pop_back();
  }
  std::cerr << line << "\n";
}

}  // namespace brdf::sim::tradeoff
