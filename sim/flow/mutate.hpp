// `brdfsim mutate`: how good is the quick RTL suite? Yosys `mutate -list` picks N mutations of a
// configuration's flattened brdf_unit (an inverted, constant or control-inverted bit of a cell
// port); `mutate -ctrl` builds one netlist that holds them all behind the input mutsel, as MCY
// does, so one Verilator build tests every mutant. The netlist is built into the model cache
// (sim/models/model_cache.hpp, with its mutsel input) and loaded, and each mutant streams the
// regression's sets (sim/regression.hpp) against the golden model. A mutant whose every output
// matches survives; a survivor is equivalent if the exhaustive sweep (and a long back-pressure
// stream) finds no difference either, and otherwise a test gap.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim::mutate {

struct Options {
  const arch::Config* arch = nullptr;
  int mutants = 500;
  std::uint64_t seed = 1;
  std::string out;       ///< mutation.json, mutation.txt; the netlist and its build in OUT/work
  unsigned threads = 0;  ///< 0: every hardware thread
  bool classify = true;  ///< sweep each survivor exhaustively
  /// Reuse the verdicts an earlier run into the same OUT wrote for the same netlist
  /// (OUT/work/verdicts/ID), so an interrupted classification goes on where it stopped.
  bool resume = false;
};

/// One line of `mutate -list`, and what became of it.
struct Mutant {
  int id = 0;  ///< its mutsel value, 1..N
  std::string mode;
  std::string
      module;  ///< the RTL module of its source line (the netlist is flat: brdf_unit without one)
  std::string cell, src;  ///< the netlist cell; its innermost source line, rtl/...
  std::string options;    ///< the line's options, given back to `mutate -ctrl`
  std::string killed_by;  ///< the first regression set that failed; empty: survived
  std::string detail;     ///< that set's first difference, or the survivor's (test gap)
  std::string verdict;    ///< "killed", "equivalent" or "test_gap" ("survived" unclassified)
};

struct Report {
  std::string arch;
  int mutants = 0, killed = 0, survived = 0, equivalent = 0, test_gaps = 0;
  std::uint64_t seed = 0;
  double score = 0;  ///< killed / (mutants - equivalent)
  bool classified = false;
  std::vector<std::pair<std::string, std::size_t>> sets;  ///< name, vectors
  std::vector<int> kills_per_set;
  double build_s = 0, grade_s = 0, classify_s = 0;
  std::vector<Mutant> list;
};

/// The Yosys scripts (sim/flow/templates/mutate_list.ys, mutate_apply.ys) of the design as
/// mutate sees it (`files` flattened, word-level cells, the ROMs kept as memories): the first
/// lists `count` mutations (seed `seed`) into `list`; the second applies the `mutate -ctrl` lines
/// of `apply` and writes the netlist to `netlist`.
std::string list_script(const std::vector<std::string>& files, const arch::Config& a, int count,
                        std::uint64_t seed, const std::string& list);
std::string apply_script(const std::vector<std::string>& files, const arch::Config& a,
                         const std::string& apply, const std::string& netlist);

/// OUT/work/mutant_top.v (mutant_top.v): the mutant netlist's brdf_unit behind a wrapper that
/// samples every input at the falling edge, with a `mutsel_width`-bit mutant select.
std::string wrapper_text(const arch::Config& a, int mutsel_width);

/// The mutations of a `mutate -list` output file; a line that is not one is an error.
std::vector<Mutant> parse_list(const std::string& text);

/// The whole flow. Throws std::runtime_error when a tool fails or the unmutated netlist does not
/// pass the regression (the flow itself would be wrong).
Report run(const Options& opts, const std::function<void(const std::string&)>& progress);

std::string to_json(const Report& r);
std::string to_table(const Report& r);

}  // namespace brdf::sim::mutate
