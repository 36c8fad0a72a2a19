// The gate engine's code generator: a Netlist (sim/gates/netlist.hpp) as C++ in which every gate
// is one bitwise operation over a Word of W one-bit lanes (W independent copies of the unit, W
// vectors a clock), compiled at run time (sim/gates/load_gate_unit.hpp) with
// sim/gates/gate_runtime.hpp. The unit runs at full rate only: rst_ni, in_valid_i and out_ready_i
// are tied high and folded away as constants before any code is written, so the handshake's
// stall logic costs nothing; each flop starts in its post-reset state (its clear or preset
// evaluated with rst_ni low).
#pragma once

#include <string>

#include "sim/gates/netlist.hpp"

namespace brdf::sim::gates {

struct CodegenOptions {
  int cos_width = 16;
  /// A step that also writes every entry of Netlist::cell_outputs, whose toggles the runtime
  /// counts (for the energy estimate), in place of the plain one.
  bool count_toggles = false;
};

/// The plug-in source: includes sim/gates/gate_runtime.hpp and defines brdf_make_gate_unit().
/// Throws std::runtime_error when a port is missing or a flop's reset state depends on more
/// than rst_ni.
std::string generate_cpp(const Netlist& n, const CodegenOptions& o);

}  // namespace brdf::sim::gates
