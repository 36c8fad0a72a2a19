// Running external tools (gnuplot, fst2vcd, Icarus, Yosys, nextpnr, the SystemC pipeline)
// through /bin/sh.
#pragma once

#include <cmath>
#include <string>

namespace brdf::util {

/// `s` as one single-quoted /bin/sh word.
std::string shell_quote(const std::string& s);

struct CmdResult {
  std::string out;  ///< the command's standard output (redirect stderr in the command to catch it)
  int status = 0;   ///< wait status, as pclose() and system() return it; 0: exit code 0
  double total_s = 0;
  double marker_s = NAN;  ///< when the marker line arrived; NaN: never, or no marker given
  /// The exit code; -1 when the shell did not exit normally (killed by a signal).
  int exit_code() const;
};

/// Runs `cmd` under /bin/sh, capturing its standard output (stderr stays the caller's unless the
/// command redirects it). With a `marker`, records when an output line equal to it arrived: a
/// command that echoes a marker between two steps splits its wall time. Throws
/// std::runtime_error when the shell cannot be started.
CmdResult run_cmd(const std::string& cmd, const std::string& marker = "");

/// Runs `cmd` with its output (both streams) in file `log`; when it fails, throws
/// std::runtime_error naming `what`, the exit code and the log, with the log's last lines.
void run_or_throw(const std::string& what, const std::string& cmd, const std::string& log);

}  // namespace brdf::util
