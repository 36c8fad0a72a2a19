// Waveforms of a sweep slice: the FST (or VCD) of the unit over chosen (n, cos) vectors, and a
// GTKWave save file that groups the signals by pipeline stage in sensible radixes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/harness.hpp"

namespace brdf::sim {

struct TraceSignal {
  std::string path;  ///< full hierarchical name as GTKWave shows it, with [msb:lsb]
  int width;
};

/// Signals declared in a VCD header (the part before $enddefinitions).
std::vector<TraceSignal> vcd_signals(const std::string& vcd_header);

/// A .gtkw save file for `dumpfile`: the ports first (inputs, then outputs), then one group per
/// pipeline stage (signals named sK_* in any module), then the rest; signed decimal for
/// two's-complement quantities, decimal for unsigned ones, binary for single bits.
std::string gtkw_save_file(const std::string& dumpfile, const std::vector<TraceSignal>& signals);

/// Streams `vectors` through a fresh unit of architecture `arch` with an FST trace into
/// `fst_path`.
void write_wave(const std::vector<Vector>& vectors, const std::string& fst_path, const std::string& arch);

}  // namespace brdf::sim
