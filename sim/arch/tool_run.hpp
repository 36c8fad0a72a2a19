// Running the external tools of `brdfsim tradeoff` (Yosys, nextpnr, gnuplot) and the file helpers
// of its cache: shared by tradeoff.cpp and tradeoff_plots.cpp.
#pragma once

#include <cmath>
#include <string>

namespace brdf::sim::tradeoff {

std::string read_all(const std::string& path);  ///< throws std::runtime_error naming the path
bool exists(const std::string& path);
/// FNV-1a 64 as 16 hex digits: the cache key of a text.
std::string hash_hex(const std::string& text);
/// s in single quotes for /bin/sh.
std::string shell_quote(const std::string& s);

/// A line the place-and-route command echoes between synth_ice40 and nextpnr: its arrival
/// splits the wall time of the two.
extern const char* const kSynthDone;

struct CmdResult {
  std::string out;  ///< stdout and stderr
  int rc = 0;
  double total_s = 0;
  double marker_s = NAN;  ///< when the kSynthDone line arrived; NaN: never
};

/// Runs `cmd` under /bin/sh with stderr joined to stdout.
CmdResult run_cmd(const std::string& cmd);

}  // namespace brdf::sim::tradeoff
