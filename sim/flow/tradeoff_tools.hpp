// The tool runs of one architecture in `brdfsim tradeoff`: Yosys and nextpnr-ice40, cached in
// the shared cache (sim/flow/tradeoff_cache.hpp).
//
// A Yosys run for the generic `synth` (the cell count), then per device one synth_ice40 and one
// nextpnr-ice40, each the same script as the separate runs always were (sharing one parse was
// measured to change Yosys's results: tradeoff_tools.cpp). For a device with DSPs, synth_ice40
// -dsp stops after its coarse stage, where every multiplier has become SB_MAC16s, and an
// assertion on their count ends the script before the doomed rest when they exceed the device's
// DSPs; the device is then synthesised with every multiplier in LUTs. No full -dsp synthesis
// and no nextpnr run is spent on a design whose DSPs do not fit.
//
// Every tool runs in a work folder of the cache holding the configuration's own RTL
// (sim::config_rtl: its ROM package has that configuration's tables alone) under `rtl/`, so the
// netlists (whose cell names hold source paths) are the same from any checkout and any --out,
// and the cache key needs no path. A device whose LUTs the generic cell count already overflows
// gets neither synth_ice40 nor nextpnr (PnrResult::skipped).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tradeoff.hpp"
#include "sim/models/config_rtl.hpp"

namespace brdf::sim::tradeoff {

/// What every architecture's tool runs share, fixed once per trade-off run.
struct ToolContext {
  std::string cache_dir;
  std::vector<const pnr::Device*> devices;  ///< empty: no place and route
  std::string harness_dir;  ///< where the generated harnesses are written for the reader
  bool cache_only = false;  ///< run no tool: a result the cache lacks comes back empty
  /// Called as each tool starts ("yosys exp2log2") and ends (cached or not).
  std::function<void(const std::string& what)> started;
  std::function<void(const std::string& what, bool cached)> finished;
};

/// A configuration's RTL as the tools read it (sim::tool_rtl(): a manifest configuration reads the
/// committed package and keeps its cell counts and cache entries): the files to write under a
/// work folder's rtl/, their paths there in compile order, and every path with its text (part of
/// each cache key: the generated ROM package makes keys differ where tables differ).
struct ConfigRtl {
  std::vector<SourceFile> sources;
  std::vector<std::string> files;  ///< "rtl/common/brdf_pkg.sv", ...
  std::string text;
};
ConfigRtl config_rtl_for_tools(const arch::Config& a);

/// The RTL every tool flow reads (tool_rtl(a)) written under `dir` as dir/rtl/<path>: those
/// paths, in compile order (formal and mutate; the trade-off, ASIC and gate runs name them
/// relative to their work folder, as ConfigRtl::files).
std::vector<std::string> write_tool_rtl(const arch::Config& a, const std::string& dir);

/// The generic synthesis (sim/flow/templates/synth_generic.ys): `stat` of `a`'s flattened top.
std::string generic_synth_script(const std::vector<std::string>& files, const arch::Config& a);

/// synth_ice40 of the harness module `harness` (read from harness.sv) into ID.json, ending with
/// the log line "brdfsim-synth-done ID" (synth_ice40.ys). With `dsps` >= 0, synth_ice40 -dsp
/// (synth_ice40_dsp.ys): it stops after the coarse stage, where every multiplier is an SB_MAC16,
/// prints their count and asserts that it is at most `dsps`, so the script ends there when they
/// do not fit, before the rest of the synthesis and any nextpnr run.
std::string ice40_script(const std::vector<std::string>& files, const std::string& harness,
                         const std::string& id, int dsps);

/// OSU 0.18 um figures of one architecture (sim/flow/asic.hpp).
struct AsicResult {
  std::optional<double> area_um2, critical_ns;
  std::optional<long> cells;
  std::string note;  ///< why a figure is missing
  double tool_s = 0;
  bool cached = false;
};

struct ToolResult {
  std::optional<long> yosys_cells;  ///< generic `synth` cells of the bare unit
  AsicResult asic;
  std::vector<PnrResult> pnr;  ///< one per ToolContext::devices, in order
  double yosys_s = 0;          ///< wall s of the Yosys runs, from the runs that filled the cache
  bool cached = true;          ///< every figure from the cache
};

/// The cache folder and the devices (each configuration's RTL is sim::config_rtl()'s).
ToolContext tool_context(const std::string& cache_dir, const std::vector<std::string>& devices,
                         bool pnr, const std::string& harness_dir);

/// Why a LUT mapping (`dsp` false; a -dsp plan is never judged) of the unit cannot fit `dev`, so
/// that neither synth_ice40 nor nextpnr runs for it; empty when it may fit: too many generic
/// Yosys cells per LC of `dev`, or an earlier device's LUT mapping (`earlier_lut`, in its own
/// harness) well over `dev`'s LCs (the margins and their measurements: tradeoff_tools.cpp).
std::string unplaceable(const pnr::Device& dev, bool dsp, long generic_cells,
                        const PnrResult* earlier_lut);

/// Yosys (and with devices nextpnr) for architecture `a`. Throws std::runtime_error when the
/// generic synthesis fails; a device that fails or does not fit gets a note instead.
ToolResult run_tools(const ToolContext& ctx, const arch::Config& a);

/// The nextpnr-ice40 figures of one log (utilisation, Fmax with DSP paths, the failure note).
/// 12,345: the thousands separators of the tables and notes.
std::string with_commas(long v);

/// `path` (the cache file) is named in the notes that send the reader to the log.
void read_pnr_log(const std::string& log, bool ok, const pnr::Device& dev, const std::string& path,
                  PnrResult& p);

}  // namespace brdf::sim::tradeoff
