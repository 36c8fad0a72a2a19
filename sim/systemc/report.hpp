// The report of one SystemC pipeline run: what the scoreboard found, the cycle counts, and the
// simulated and wall-clock times. Printed as text and written as JSON (--json).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace brdf::sc {

struct RunReport {
  // Configuration
  std::string source;  ///< "random" or the fragment file
  std::string label;   ///< name of the fragment stream in the frame-time line
  std::uint64_t seed = 1;
  unsigned units = 1;
  std::string dispatch;
  unsigned rate = 1;
  unsigned in_fifo_depth = 0, unit_fifo_depth = 0;
  double stall = 0.0, gap = 0.0;
  double clock_mhz = 0.0;  ///< effective: 1 / the period in whole picoseconds
  std::uint64_t period_ps = 0;
  // Scoreboard
  std::uint64_t transactions = 0;  ///< fragments the source had to send
  std::uint64_t sent = 0, accepted = 0, delivered = 0;
  std::uint64_t mismatches = 0, lost = 0, duplicated = 0, out_of_order = 0;
  bool timed_out = false;
  // Cycles
  std::uint64_t cycles = 0;        ///< rising edges up to the last delivery, reset included
  std::uint64_t stall_cycles = 0;  ///< unit-cycles with a result held by back-pressure
  std::uint64_t source_blocked_cycles = 0;  ///< input FIFO full when the source had fragments
  std::uint64_t dispatch_blocked_cycles = 0;
  std::uint64_t unit_starved_cycles = 0;  ///< unit-cycles out of reset with no fragment offered
  std::uint64_t gap_cycles = 0;
  std::uint64_t latency_min = 0, latency_max = 0;  ///< accept to delivery, cycles
  double latency_mean = 0.0;
  std::vector<std::uint64_t> delivered_per_unit;
  // Times
  double simulated_s = 0.0;                       ///< cycles / f_clk
  double elaboration_wall_s = 0.0, wall_s = 0.0;  ///< wall: sc_start() until the end of the run

  bool pass() const {
    return mismatches == 0 && lost == 0 && duplicated == 0 && out_of_order == 0 && !timed_out &&
           delivered == transactions;
  }
  double results_per_cycle() const { return cycles ? double(delivered) / double(cycles) : 0.0; }
  double results_per_sim_s() const { return simulated_s > 0 ? delivered / simulated_s : 0.0; }
  double results_per_wall_s() const { return wall_s > 0 ? delivered / wall_s : 0.0; }
  double cycles_per_wall_s() const { return wall_s > 0 ? cycles / wall_s : 0.0; }

  nlohmann::json to_json() const;
  std::string to_text() const;
};

}  // namespace brdf::sc
