// `brdfsim formal`: the stream contract of brdf_unit (the properties P1..P5 in the `ifdef FORMAL
// block of rtl/common/brdf_unit.sv) proven for each configuration's top with Yosys and
// yosys-smtbmc: BMC, k-induction, and every cover reached (no proof is vacuous). The arithmetic
// is cut (each $mul and $div output a free value): the properties are about the shell and the
// enables, and the tag of P4 is the side band the shell carries beside the core.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim::formal {

struct Options {
  std::vector<const arch::Config*> archs;  ///< the configurations to prove
  int depth = 0;        ///< BMC and induction steps; 0: latency + 4 per configuration
  std::string rtl_dir;  ///< the rtl/ folder whose brdf.f is read (default: this build's)
  std::string out;      ///< the models, logs and counterexample traces go here
  std::string solver = "z3";
  int jobs = 1;  ///< configurations proven at once
};

/// One yosys-smtbmc run: BMC (`bmc`), k-induction (`induction`) or cover (`cover`).
struct Check {
  std::string mode;
  bool passed = false;
  double seconds = 0;
  std::vector<std::string> failed;   ///< asserts that failed (bmc, induction), covers unreached
  std::vector<std::string> reached;  ///< cover: "name@step"
  std::string trace;                 ///< the counterexample VCD, when one was written
  std::string log;                   ///< the run's log file
};

struct ConfigResult {
  std::string arch;
  int latency_cycles = 0;
  int depth = 0;
  std::vector<Check> checks;  ///< bmc, induction, cover
  std::string error;          ///< a tool that did not run (Yosys failed, solver missing)
  bool proven() const;
};

/// Proves every configuration of `opts` (in parallel, opts.jobs at once), calling `progress`
/// with a line after each configuration. Throws InputError for a missing rtl/brdf.f.
std::vector<ConfigResult> run(const Options& opts,
                              const std::function<void(const std::string&)>& progress);

/// The Yosys script (sim/flow/templates/formal.ys) that writes the SMT-LIB model of `a` from
/// `files` into `smt2`: the properties in, every $mul and $div output cut to a free value, the
/// asynchronous reset made synchronous so the solver can step it. Written as OUT/ARCH/yosys.ys.
std::string yosys_script(const std::vector<std::string>& files, const arch::Config& a,
                         const std::string& smt2);

/// The parsed verdict of one yosys-smtbmc log (exposed for the tests).
Check parse_log(const std::string& mode, const std::string& log_text, int exit_code);

/// formal.json's text.
std::string to_json(const Options& opts, const std::vector<ConfigResult>& results);
/// The readable table (formal.txt).
std::string to_table(const std::vector<ConfigResult>& results);

}  // namespace brdf::sim::formal
