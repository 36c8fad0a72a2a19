// `brdfsim tradeoff`: every architecture swept against its golden model and against cos^n,
// with its cost (latency, multipliers, table bits, Yosys cells, optionally iCE40 LUTs and
// Fmax), written as tradeoff.json, tradeoff.md and Pareto plots.
//
// Synthesis results are cached in OUT/cache by a hash of the RTL files and the command, so a
// rerun after a C++-only change costs only the sweeps.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace brdf::sim::tradeoff {

struct Options {
  std::string out = "tradeoff-out";
  std::vector<std::string> archs;  ///< empty: all
  bool quick = false;      ///< a slice of n codes instead of all 1024
  bool skip_synth = false; ///< no Yosys at all
  bool skip_pnr = false;   ///< no synth_ice40 / nextpnr-ice40
  bool plots = true;
  unsigned threads = 0;
  bool progress = true;
};

struct Row {
  std::string arch, config, top;
  std::uint64_t vectors = 0, mismatches = 0;
  double max_abs = 0, max_rel_core = 0, rms = 0, display_share = 0;
  int max_abs_n = 0;
  std::uint32_t max_display = 0;
  std::uint64_t monotonic_violations = 0;
  int latency_cycles = 0, initiation_interval = 1, multipliers = 0;
  std::string multiplier_widths;
  std::int64_t table_bits = 0;
  std::optional<long> yosys_cells;
  std::optional<long> ice40_luts;
  std::optional<double> fmax_mhz;
  std::string pnr_note;  ///< why there is no iCE40 figure, when place and route failed
  double sweep_s = 0;
};

std::vector<Row> run(const Options& opts);
nlohmann::ordered_json to_json(const std::vector<Row>& rows, const Options& opts);
std::string to_markdown(const std::vector<Row>& rows, const Options& opts);
void write_plots(const std::vector<Row>& rows, const std::string& dir);

}  // namespace brdf::sim::tradeoff
