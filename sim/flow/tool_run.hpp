// What tradeoff.cpp and tradeoff_plots.cpp share about the external tools of `brdfsim tradeoff`
// (Yosys, nextpnr, gnuplot): the cache key of a tool run and the marker line that splits its
// wall time. Running them is sim/util/process.hpp.
#pragma once

#include <string>

namespace brdf::sim::tradeoff {

/// FNV-1a 64 as 16 hex digits: the cache key of a text.
std::string hash_hex(const std::string& text);

/// A line the place-and-route command echoes between synth_ice40 and nextpnr: its arrival
/// splits the wall time of the two.
extern const char* const kSynthDone;

}  // namespace brdf::sim::tradeoff
