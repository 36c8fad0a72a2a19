// `brdfsim tradeoff`: every architecture swept against its golden model and against cos^n,
// with its cost (latency, multipliers, table bits, Yosys cells, optionally iCE40 logic cells,
// DSPs and Fmax per device, and from the primary device's Fmax latency in ns and throughput),
// written as tradeoff.json, tradeoff.md and Pareto plots.
//
// Place and route runs on a generated harness around the unit (sim/flow/pnr_wrapper.hpp: one
// flop stage on every port), so Fmax is register to register. The tool runs
// (sim/flow/tradeoff_tools.hpp) go on in parallel with each other and with the sweeps; tool
// results and sweeps are kept in a cache shared by every --out (sim/flow/tradeoff_cache.hpp):
// keyed by the RTL text, the tool versions and the scripts, and for sweeps by the executable.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim::tradeoff {

struct Options {
  std::string out = "tradeoff-out";
  std::string cache_dir;           ///< the shared cache (util::cache_root())
  std::vector<std::string> archs;  ///< empty: all
  bool quick = false;              ///< a slice of n codes instead of all 1024
  bool skip_synth = false;         ///< no Yosys at all
  bool skip_pnr = false;           ///< no synth_ice40 / nextpnr-ice40
  /// pnr::Device ids to place on; the first is the primary device (latency_ns, throughput).
  std::vector<std::string> devices = {"hx8k", "up5k"};
  bool plots = true;
  unsigned threads = 0;  ///< sweep threads, 0: every core
  unsigned jobs = 0;     ///< tool processes at once, 0: one per core
  bool progress = true;
  /// pJ per fragment of an architecture's OSU netlist (sim/gates/energy.hpp), given by the
  /// caller (the gate engine is built on this library); unset: no energy column.
  std::function<double(const arch::Config& arch)> energy;
};

/// One place and route of the unit inside its harness on one iCE40 device.
struct PnrResult {
  std::string device;                   ///< pnr::Device::id
  std::string harness;                  ///< "registered" or "shift" (pnr::harness_name)
  bool dsp = false;                     ///< synthesised with synth_ice40 -dsp
  std::optional<long> lcs, dsps, rams;  ///< used, from nextpnr's utilisation (even when over)
  long lc_capacity = 0, dsp_capacity = 0;
  std::optional<double> fmax_mhz;      ///< post-route Fmax of clk_i, paths through DSPs included
  std::optional<double> fmax_clk_mhz;  ///< nextpnr's own clk_i figure (leaves DSP paths out)
  bool dsp_paths = false;              ///< fmax_mhz had to add paths through DSPs
  bool skipped = false;  ///< not synthesised for the device: its generic cells cannot fit (note)
  std::string note;      ///< no Fmax (does not fit, failed), or a fallback taken
  std::optional<double> pnr_s;  ///< wall s of nextpnr, from the run that filled the cache
  bool cached = false;          ///< figures from the cache
};

struct Row {
  std::string arch, config, top;
  std::vector<std::pair<std::string, int>> knobs;   ///< Config::knobs
  std::vector<std::pair<std::string, int>> params;  ///< Config::params: brdf_unit's, in the JSON
  /// Against the continuous cos each code stands for (ErrorStats::add_cell): the unit, and an
  /// ideal unit (exact t^n rounded to the output), whose error is the quantisation floor.
  double max_abs_cell = 0, max_abs_cell_ideal = 0;
  int cos_width = 16;  ///< in_cos_i bits (Config::cos_width)
  /// The trade-off's target: max abs <= 1/1024 at every n and code, <= 3 multipliers, one result
  /// per clock, 16-bit input. recommended: the target row with the fewest Yosys cells (table
  /// bits without synthesis); see mark_target().
  bool meets_target = false, recommended = false;
  /// The faithful target: max abs < 2^-15 at every n and code, <= 4 multipliers,
  /// <= 64 kbit of tables, one result per clock, 16-bit input; recommended_faithful: the
  /// cheapest such row by the same cost as `recommended`.
  bool meets_faithful = false, recommended_faithful = false;
  /// Per legal n swept: {max abs, max abs continuous input, ideal unit's}.
  std::map<int, std::array<double, 3>> per_n_err;
  std::uint64_t vectors = 0, mismatches = 0;
  double max_abs = 0, max_rel_core = 0, rms = 0, display_share = 0;
  int max_abs_n = 0;
  std::uint32_t max_display = 0;
  std::uint64_t monotonic_violations = 0;
  std::uint64_t not_nearest = 0;  ///< outputs other than the correctly rounded code
  int latency_cycles = 0, initiation_interval = 1, multipliers = 0;
  std::string multiplier_widths;
  std::int64_t table_bits = 0;
  std::optional<long> yosys_cells;
  double yosys_s = 0;  ///< wall s of the row's Yosys runs: generic and every device's synth_ice40
  // iCE40 place and route (empty / unset with --skip-pnr): every device, then the primary's.
  std::vector<PnrResult> pnr;
  std::string family;                    ///< Config::family: one plot colour per family
  std::optional<long> ice40_lcs;         ///< primary device's logic cells
  std::optional<double> fmax_mhz;        ///< primary device's Fmax
  std::optional<double> latency_ns;      ///< latency_cycles * 1000 / fmax_mhz
  std::optional<double> throughput_mps;  ///< million results/s: fmax_mhz / initiation_interval
  std::string pnr_note;                  ///< why the primary device has no figure, when it has none
  /// OSU 0.18 um (sim/flow/asic.hpp): area, cells, critical path; unset without synthesis.
  std::optional<double> asic_area_um2, asic_critical_ns;
  std::optional<long> asic_cells;
  std::string asic_note;
  std::optional<double> energy_pj;  ///< Options::energy's figure
  double sweep_s = 0;               ///< from the run that filled the cache
  bool sweep_cached = false;        ///< the sweep's figures from the cache
};

std::vector<Row> run(const Options& opts);
/// --quick's slice of n codes: both ends, small n, and the codes around the powers of two.
std::vector<std::uint32_t> quick_n_codes();
/// Sets meets_target and recommended on every row (run() calls it).
void mark_target(std::vector<Row>& rows);
constexpr double kTargetMaxAbs = 1.0 / 1024;  ///< "visually lossless": the trade-off's target
constexpr int kTargetMults = 3;
constexpr double kFaithfulMaxAbs = 1.0 / 32768;  ///< one Q1.15 output LSB, strictly below
constexpr int kFaithfulMults = 4;
constexpr std::int64_t kFaithfulTableBits = 65536;  ///< fits an iCE40 HX8K's or UP5K's block RAM
nlohmann::ordered_json to_json(const std::vector<Row>& rows, const Options& opts);
std::string to_markdown(const std::vector<Row>& rows, const Options& opts);
void write_plots(const std::vector<Row>& rows, const std::string& dir);

}  // namespace brdf::sim::tradeoff
