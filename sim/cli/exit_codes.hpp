// The exit codes of every executable of the tree, in one place: 0 done (or --help), 2 bad options
// or bad input (the message names the bad value), 1 anything else (a failed check, an internal
// error), and kExitCheckpointed for a sweep stopped by a signal. brdfsim, brdf_sc_pipeline and
// brdf_tlm parse and run through these two functions.
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "sim/util/error.hpp"

namespace brdf::cli {

/// `brdfsim sweep` stopped by SIGINT or SIGTERM after writing its checkpoint: run it again with
/// --resume. EX_TEMPFAIL of sysexits.h ("try again later"), so Slurm's RequeueExit can name it.
constexpr int kExitCheckpointed = 75;

/// Parses the command line into `app`. Returns -1 to go on; otherwise the exit code: 0 after
/// --help, 2 after a bad option (CLI11 prints the message naming it).
inline int parse_args(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return -1;
}

/// run()'s exit code, or 2 for an InputError and 1 for any other exception, each printed as
/// "prog: error: ..." or "prog: internal error: ...".
template <class Run>
int run_reporting(const char* prog, Run&& run) {
  try {
    return run();
  } catch (const InputError& e) {
    std::cerr << prog << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prog << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace brdf::cli
