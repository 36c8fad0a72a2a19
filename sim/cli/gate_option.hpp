// --engine gates and --netlist for the commands that run a unit at full rate (sweep, eval): the
// gate engine (sim/gates/gate_engine.hpp) in place of the Verilated model.
#pragma once

#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "sim/cli/command.hpp"
#include "sim/gates/gate_engine.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

constexpr const char* kNetlistHelp =
    "generic (Yosys's gates, abc -g) or osu018 (mapped to the OSU 0.18 um standard cells)";

struct GateOption {
  std::string engine = "rtl", netlist = "generic";
  bool on() const { return engine == "gates"; }
  std::string engine_name() const { return "gates-" + netlist; }
};

inline void add_gate_options(CLI::App& sub, GateOption& g) {
  sub.add_option(
         "--engine", g.engine,
         "rtl (the Verilated lanes model, the reference) or gates (the synthesised netlist, "
         "bit-sliced over the CPU's widest word; full rate only: no waveforms, back-pressure or X)")
      ->check(CLI::IsMember({"rtl", "gates"}))
      ->capture_default_str();
  sub.add_option("--netlist", g.netlist, std::string("With --engine gates: ") + kNetlistHelp)
      ->check(CLI::IsMember({"generic", "osu018"}))
      ->capture_default_str();
}

/// Builds (or loads from the cache) the gate engine and reports the word width on stderr.
inline std::function<std::unique_ptr<sim::RtlUnit>()> gate_factory(const GateOption& g,
                                                                   const arch::Config& a,
                                                                   bool progress) {
  sim::gates::NetlistKind kind;
  try {
    kind = sim::gates::parse_netlist_kind(g.netlist);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--netlist: ") + e.what());
  }
  auto say = [progress](const std::string& m) {
    if (progress) std::cerr << "gates: " << m << "\n";
  };
  const auto e = sim::gates::gate_engine(a, kind, false, util::cache_root(), say);
  long cells = 0;
  for (const auto& [type, k] : e->netlist.cell_counts) cells += k;
  std::cerr << "gates: " << a.name << ", " << sim::gates::kind_name(kind) << " netlist (" << cells
            << " cells, " << e->netlist.flops.size() << " flops), " << e->isa.name << ": "
            << e->isa.lanes << " lanes a word\n";
  return e->factory();
}

}  // namespace brdf::cli
