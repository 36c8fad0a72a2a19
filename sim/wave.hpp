// Waveforms of a sweep slice: the FST (or VCD) of the unit over chosen (n, cos) vectors, and a
// GTKWave save file that groups the signals by pipeline stage in sensible radixes.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "sim/harness.hpp"
#include "sim/models/config_rtl.hpp"

namespace brdf::sim {

struct TraceSignal {
  std::string path;  ///< full hierarchical name as GTKWave shows it, with [msb:lsb]
  int width;
};

/// Signals declared in a VCD header (the part before $enddefinitions).
std::vector<TraceSignal> vcd_signals(const std::string& vcd_header);

/// The paths (without [msb:lsb]) of the `signals` the RTL declares `signed`: each scope of the
/// trace is taken for the module of `rtl` that declares the most of its signals (an instance's
/// scope holds its module's ports and locals), so one name may be signed in one module and
/// unsigned in another. The RTL is the one source: no list of names to keep up to date.
std::set<std::string> signed_signals(const std::vector<TraceSignal>& signals,
                                     const std::vector<SourceFile>& rtl);

/// A .gtkw save file for `dumpfile`: the ports first (inputs, then outputs), then one group per
/// pipeline stage (signals named sK_* in any module), then the rest; signed decimal for the
/// `signed_paths` (signed_signals()), decimal for other buses, binary for single bits. The zoom
/// shows the same number of clocks per pixel whatever the trace's clock period `period_ps`.
std::string gtkw_save_file(const std::string& dumpfile, const std::vector<TraceSignal>& signals,
                           const std::set<std::string>& signed_paths, std::uint64_t period_ps);

/// Streams `vectors` through a fresh unit of architecture `arch` with an FST trace into
/// `fst_path`, one clock lasting `period_ps` of trace time (RtlUnit::open_trace).
void write_wave(const std::vector<Vector>& vectors, const std::string& fst_path,
                const arch::Config& arch, std::uint64_t period_ps);

/// `path` without its extension ("a/b.fst" -> "a/b"; a dot in a directory name is not one).
std::string path_stem(const std::string& path);

/// What `brdfsim wave` writes: the waveform of `vectors` through architecture `arch` in `out`
/// (FST, or VCD converted with
/// fst2vcd when `vcd`) and a GTKWave save file `path_stem(out).gtkw` for it, each written whole
/// or not at all. Returns the signals of the trace. Throws std::runtime_error when fst2vcd
/// (gtkwave) is missing or fails, InputError when `out` cannot be written.
std::vector<TraceSignal> write_wave_files(const std::vector<Vector>& vectors,
                                          const std::string& out, bool vcd,
                                          const arch::Config& arch, std::uint64_t period_ps);

}  // namespace brdf::sim
