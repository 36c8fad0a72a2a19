// A synthesised brdf_unit as the gate engine sees it: a graph of one-bit nodes (inputs, flop
// outputs, constants and AND/OR/XOR/NOT/MUX) plus the flops, read from Yosys's `write_json`.
// Two kinds of netlist: Yosys's internal gates ($_AND_, $_DFFE_PN0P_, ...: `synth; abc -g ...`)
// and a netlist of standard cells, whose Boolean functions and flip-flops come from the library
// (sim/gates/liberty.hpp). Every cell output is one node, so toggles can be counted per cell.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/gates/liberty.hpp"

namespace brdf::sim::gates {

enum class Op : std::uint8_t { kZero, kOne, kInput, kQ, kBuf, kNot, kAnd, kOr, kXor, kMux };

/// kInput: `a` indexes Netlist::inputs; kQ: `a` indexes Netlist::flops; kMux: a ? c : b.
struct Node {
  Op op;
  int a = -1, b = -1, c = -1;
};

/// A positive-edge flop: q <= en ? d : q, forced to 0 while `clear` is 1 and to 1 while `preset`
/// is (clear wins). -1: no enable (always loads), no clear, no preset.
struct Flop {
  int d = -1, en = -1, clear = -1, preset = -1;
  int q = -1;  ///< its kQ node
};

/// One bit of a top-level port.
struct PortBit {
  std::string port;
  int bit = 0;
  int node = -1;
};

/// A cell output (what dissipates when it toggles), for the energy estimate.
struct CellOutput {
  std::string cell, type, pin;
  int node = -1;
  std::vector<std::string> fanout_pins;  ///< "TYPE/PIN" of every cell input it drives
};

struct Netlist {
  std::vector<Node> nodes;
  std::vector<Flop> flops;
  std::vector<PortBit> inputs, outputs;  ///< kInput nodes, in the order of their `a`
  std::vector<CellOutput> cell_outputs;
  std::map<std::string, long> cell_counts;  ///< per cell type
  /// The node of port `port` bit `bit` (an input's kInput node, an output's driver).
  int port_node(const std::string& port, int bit, bool output) const;
};

/// The netlist of module `top` in Yosys JSON text. Cells that are not Yosys internal gates are
/// looked up in `lib` (nullptr: none allowed). Throws std::runtime_error naming an unsupported
/// cell (a latch, a negative-edge flop, a tristate) or a combinational loop.
Netlist read_yosys_json(const std::string& json, const std::string& top, const Library* lib);

}  // namespace brdf::sim::gates
